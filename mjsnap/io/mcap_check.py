"""Every check an MCAP file allows, before anything in it is believed.

What the ``mcap`` package (1.6) checks, and what it leaves: its ``StreamReader(validate_crcs=True)`` checks
each chunk's CRC and the data section's (``DataEnd``); no reader of it checks the summary's CRC (``Footer``),
an attachment's, that the message indexes list the messages their chunk holds, or that the chunk index points
at chunks, and a flipped byte in any of those is read as data.  ``verify`` is for those: it walks the file
record by record (MCAP spec, mcap.dev/spec).  It decompresses each chunk to compare it with its message
index, so the two CRCs the library would check cost one ``zlib.crc32`` each here; running the library's reader
as well would decompress every chunk twice.  It checks:

- the magic at both ends and that every record fits in the file;
- each chunk: its compression, its uncompressed size and CRC, and the records inside it;
- each chunk's message index against the messages the chunk really holds;
- each attachment's CRC;
- the data section's CRC, and the summary's;
- the chunk index of the summary against the chunks where it points.

It raises ``DamagedMcap`` naming the first check that failed.  The codecs (zstandard,
lz4) are the ones the ``mcap`` package itself depends on.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass

MAGIC = b"\x89MCAP0\r\n"
HEADER, FOOTER, CHUNK, MESSAGE_INDEX, CHUNK_INDEX, ATTACHMENT, DATA_END, MESSAGE = 0x01, 0x02, 0x06, 0x07, 0x08, 0x09, 0x0F, 0x05
_FOOTER_SIZE = 1 + 8 + 8 + 8 + 4
#: A chunk that says it holds more than this is damaged (mjsnap writes chunks of about 1 MB).
MAX_CHUNK_BYTES = 1 << 30


class DamagedMcap(Exception):
    """A check of the file failed; the message names it and where."""


@dataclass(frozen=True)
class _Record:
    opcode: int
    offset: int       # of the opcode byte
    body: memoryview  # the record's content (after opcode and length)


def _records(data: memoryview, start: int, end: int, where: str):
    offset = start
    while offset < end:
        if offset + 9 > end:
            raise DamagedMcap(f"{where}: a record header at offset {offset} runs past the end")
        opcode, length = data[offset], struct.unpack_from("<Q", data, offset + 1)[0]
        if length > end - offset - 9:
            raise DamagedMcap(f"{where}: the record at offset {offset} (opcode 0x{opcode:02x}) claims {length} bytes, "
                              f"past the end")
        yield _Record(opcode, offset, data[offset + 9: offset + 9 + length])
        offset += 9 + length


def _string(body: memoryview, at: int) -> tuple[str, int]:
    (length,) = struct.unpack_from("<I", body, at)
    if at + 4 + length > len(body):
        raise struct.error("string past the end of its record")
    return bytes(body[at + 4: at + 4 + length]).decode("utf-8"), at + 4 + length


def _decompress(compression: str, payload: bytes, size: int) -> bytes:
    if compression == "":
        return payload
    if compression == "zstd":
        import zstandard

        return zstandard.ZstdDecompressor().decompress(payload, max_output_size=size)
    if compression == "lz4":
        import lz4.frame

        return lz4.frame.decompress(payload)
    raise DamagedMcap(f"unknown chunk compression {compression!r}")


def _chunk_messages(record: _Record) -> dict[int, list[tuple[int, int]]]:
    """Check one chunk and return its messages as channel -> [(log_time, offset in the chunk)]."""
    body = record.body
    where = f"chunk at offset {record.offset}"
    _, _, size, crc = struct.unpack_from("<QQQI", body, 0)
    compression, at = _string(body, 28)
    (length,) = struct.unpack_from("<Q", body, at)
    payload = bytes(body[at + 8: at + 8 + length])
    if len(payload) != length or size > MAX_CHUNK_BYTES:
        raise DamagedMcap(f"{where}: its records' length or uncompressed size is damaged")
    try:
        records = _decompress(compression, payload, size)
    except DamagedMcap:
        raise
    except Exception as error:   # the codec's own error type: zstd.ZstdError, lz4's RuntimeError
        raise DamagedMcap(f"{where}: cannot be decompressed ({type(error).__name__})") from None
    if len(records) != size:
        raise DamagedMcap(f"{where}: uncompressed size {len(records)} differs from the {size} recorded")
    if crc != 0 and zlib.crc32(records) != crc:
        raise DamagedMcap(f"{where}: chunk CRC failed")
    messages: dict[int, list[tuple[int, int]]] = {}
    inner = memoryview(records)
    for item in _records(inner, 0, len(inner), where):
        if item.opcode == MESSAGE:
            channel, _, log_time = struct.unpack_from("<HIQ", item.body, 0)
            messages.setdefault(channel, []).append((log_time, item.offset))
    return messages


def _message_index(record: _Record) -> tuple[int, list[tuple[int, int]]]:
    channel, length = struct.unpack_from("<HI", record.body, 0)
    if 6 + length != len(record.body) or length % 16:
        raise DamagedMcap(f"message index at offset {record.offset}: its length is damaged")
    entries = [struct.unpack_from("<QQ", record.body, 6 + 16 * k) for k in range(length // 16)]
    return channel, entries


def _check_attachment(record: _Record) -> None:
    body = record.body
    _, at = _string(body, 16)
    _, at = _string(body, at)
    (length,) = struct.unpack_from("<Q", body, at)
    end = at + 8 + length
    (crc,) = struct.unpack_from("<I", body, end)
    if crc != 0 and zlib.crc32(body[:end]) != crc:
        raise DamagedMcap(f"attachment at offset {record.offset}: attachment CRC failed")


def _check_data_section(data: memoryview, end: int) -> int:
    """Walk the data section; return the offset of DataEnd."""
    chunk_messages: dict[int, list[tuple[int, int]]] | None = None
    indexed: dict[int, list[tuple[int, int]]] = {}
    chunk_offset = -1

    def close_chunk() -> None:
        if chunk_messages is not None:
            for channel in set(chunk_messages) | set(indexed):
                if sorted(chunk_messages.get(channel, [])) != sorted(indexed.get(channel, [])):
                    raise DamagedMcap(f"message index of the chunk at offset {chunk_offset}, channel {channel}: "
                                      "does not match the chunk's messages")

    for record in _records(data, len(MAGIC), end, "data section"):
        if record.opcode == MESSAGE_INDEX:
            if chunk_messages is None:
                raise DamagedMcap(f"message index at offset {record.offset}: follows no chunk")
            channel, entries = _message_index(record)
            indexed[channel] = entries
            continue
        close_chunk()
        chunk_messages, indexed = None, {}
        if record.opcode == CHUNK:
            chunk_messages, chunk_offset = _chunk_messages(record), record.offset
        elif record.opcode == ATTACHMENT:
            _check_attachment(record)
        elif record.opcode == DATA_END:
            if len(record.body) != 4:
                raise DamagedMcap(f"data end record at offset {record.offset}: its length is damaged")
            (crc,) = struct.unpack_from("<I", record.body, 0)
            if crc != 0 and zlib.crc32(data[:record.offset]) != crc:
                raise DamagedMcap("data section CRC failed")
            return record.offset
        elif record.opcode == FOOTER:
            break
    raise DamagedMcap("no data end record: the file is truncated")


def _check_summary(data: memoryview, data_end: int) -> None:
    footer = len(data) - len(MAGIC) - _FOOTER_SIZE
    if data[footer] != FOOTER:
        raise DamagedMcap("no footer record before the closing magic")
    summary_start, summary_offset_start, crc = struct.unpack_from("<QQI", data, footer + 9)
    if summary_start == 0:
        raise DamagedMcap("no summary section")
    if summary_start != data_end + 13 or not (summary_offset_start == 0 or
                                                       summary_start <= summary_offset_start <= footer):
        raise DamagedMcap("the footer's summary offsets point outside the summary")
    if crc != 0 and zlib.crc32(data[summary_start: footer + 9 + 16]) != crc:
        raise DamagedMcap("summary CRC failed")
    for record in _records(data, summary_start, footer, "summary"):
        if record.opcode == CHUNK_INDEX:
            _, _, start, length = struct.unpack_from("<QQQQ", record.body, 0)
            if start + 9 > data_end or data[start] != CHUNK or struct.unpack_from("<Q", data, start + 1)[0] + 9 != length:
                raise DamagedMcap(f"chunk index in the summary: no chunk of {length} bytes at offset {start}")


def verify(content: bytes) -> None:
    """Check everything the file's structure and CRCs allow; DamagedMcap names the first failure."""
    data = memoryview(content)
    if len(data) < 2 * len(MAGIC) + _FOOTER_SIZE or bytes(data[:len(MAGIC)]) != MAGIC:
        raise DamagedMcap("no MCAP magic at the start")
    if bytes(data[-len(MAGIC):]) != MAGIC:
        raise DamagedMcap("no MCAP magic at the end: the file is truncated")
    try:
        data_end = _check_data_section(data, len(data) - len(MAGIC))
        _check_summary(data, data_end)
    except (struct.error, UnicodeDecodeError, IndexError) as error:
        raise DamagedMcap(f"a record is malformed ({error})") from None
