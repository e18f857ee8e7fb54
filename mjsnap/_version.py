"""The one version source: pyproject.toml reads it, and point keys hash it (see CHANGELOG.md)."""

__version__ = "0.4.0"
