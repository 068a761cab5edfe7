import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))  # the oracle module

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def write_config(tmp_path):
    """Write TOML text to a config file in tmp_path; return its path."""

    def write(text, name="config.toml"):
        path = tmp_path / name
        path.write_text(text)
        return path

    return write
