"""What Foxglove itself accepts: every channel's JSON schema under the viewer's parsing rules, and the layout's paths.

The rules are those of the JSON-schema parser in Foxglove Studio's open-source code and its fork
Lichtblick (packages/mcap-support/src/parseJsonSchema.ts), restated here: a schema is an object with
``properties``; a field is one type string of boolean, string (optionally contentEncoding base64),
number, integer, object (recursively) or array (whose items have one of those types), or a oneOf of
numeric constants; anything else makes the player drop the topic.
"""

import json
from pathlib import Path

import pytest
from mcap.reader import make_reader

import mjsnap.io
from mjsnap.io.mcap_writer import McapSink
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import DisplacementRamp, Opening

LAYOUT = Path(mjsnap.io.__file__).parent / "foxglove_layout.json"
SCALARS = ("boolean", "number", "integer")


class Unsupported(ValueError):
    pass


def check_object(schema: dict, where: str) -> None:
    if schema.get("type") != "object":
        raise Unsupported(f'{where}: expected "type": "object", got {schema.get("type")!r}')
    for name, field in schema.get("properties", {}).items():
        check_field(field, f"{where}.{name}")


def check_field(field: dict, where: str) -> None:
    if isinstance(field.get("oneOf"), list):
        if not all(isinstance(alt.get("const"), (int, float)) for alt in field["oneOf"]):
            raise Unsupported(f"{where}: oneOf alternatives must have number values")
        return
    kind = field.get("type")
    if kind in SCALARS:
        return
    if kind == "string":
        if field.get("contentEncoding") not in (None, "base64"):
            raise Unsupported(f"{where}: contentEncoding {field['contentEncoding']!r}")
        return
    if kind == "object":
        check_object(field, where)
        return
    if kind == "array":
        items = field.get("items", {})
        if items.get("type") in SCALARS or (items.get("type") == "string" and "contentEncoding" not in items):
            return
        if items.get("type") == "object":
            check_object(items, where)
            return
        raise Unsupported(f"{where}: array items of type {items.get('type')!r}")
    raise Unsupported(f"{where}: type {kind!r}")


def test_the_rules_refuse_what_the_viewer_refuses():
    check_object({"type": "object", "properties": {"a": {"type": "number"}}}, "ok")
    for bad in ({"type": ["number", "null"]}, {"type": "null"}, {"type": "array", "items": {"type": ["string", "null"]}}):
        with pytest.raises(Unsupported):
            check_object({"type": "object", "properties": {"a": bad}}, "bad")


@pytest.fixture(scope="module")
def logged(tmp_path_factory):
    target = tmp_path_factory.mktemp("fox") / "run.mcap"
    run(RunParams.of(Opening.from_over_pi(0.75, 0.15), loading=DisplacementRamp(eps_max=0.05)), sinks=[McapSink(target)])
    with target.open("rb") as stream:
        reader = make_reader(stream)
        summary = reader.get_summary()
        messages: dict[str, list] = {}
        for schema, channel, message in reader.iter_messages():
            if channel.message_encoding == "json":
                messages.setdefault(channel.topic, []).append(json.loads(message.data))
    schemas = {ch.topic: summary.schemas[ch.schema_id] for ch in summary.channels.values()}
    return schemas, messages


def test_every_json_channel_parses_under_the_viewers_rules(logged):
    schemas, _ = logged
    json_topics = [t for t, s in schemas.items() if s.encoding == "jsonschema"]
    assert set(json_topics) == {"/indenter", "/contacts", "/events"}
    for topic in json_topics:
        check_object(json.loads(schemas[topic].data), topic)


def test_json_messages_are_valid_json_without_nan_or_null(logged):
    _, messages = logged

    def walk(value):
        if isinstance(value, dict):
            for v in value.values():
                walk(v)
        else:
            assert value is not None and value == value   # no null, no NaN

    for topic, rows in messages.items():
        for row in rows:
            walk(row)


def _paths(node):
    if isinstance(node, dict):
        for key, value in node.items():
            if key in ("value", "topicPath") and isinstance(value, str) and value.startswith("/"):
                yield value
            else:
                yield from _paths(value)
    elif isinstance(node, list):
        for item in node:
            yield from _paths(item)


def test_every_message_path_of_the_layout_is_a_logged_field(logged):
    schemas, messages = logged
    paths = set(_paths(json.loads(LAYOUT.read_text())))
    assert len(paths) >= 5
    for path in paths:
        topic, *fields = path.split(".")
        assert topic in schemas, f"{path}: no topic {topic}"
        if not fields:
            continue
        def has(row, keys):
            return not keys or (isinstance(row, dict) and keys[0] in row and has(row[keys[0]], keys[1:]))
        assert any(has(row, fields) for row in messages[topic]), f"{path}: the field is in no logged message"


def test_mjsnap_layout_writes_the_packaged_layout(tmp_path, capsys):
    from mjsnap.cli import main

    assert main(["layout", "-o", str(tmp_path / "l.json")]) == 0
    assert json.loads((tmp_path / "l.json").read_text()) == json.loads(LAYOUT.read_text())
