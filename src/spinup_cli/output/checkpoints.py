"""Checkpoints: each completed chunk beside the output, so a sweep can resume.

While a sweep runs, everything of it is in ``<name>.partial/``: each
completed chunk as a checkpoint (written to a temporary name and renamed, so
a kill leaves only whole files; its name carries a SHA-256 of its bytes, so a
damaged one is found and recomputed). The finished file is checked (rows,
row groups, config hash) before it is renamed into place.
"""

import hashlib
import io
import json
import re
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from ..errors import Incomplete
from .files import atomic_path
from .schema import META_PREFIX


class DamagedCheckpoint(Incomplete):
    """A checkpoint whose bytes are not those written."""


class Checkpoints:
    """The folder of completed chunks beside an output file.

    Each chunk is ``chunk-<index>-<sha256 of its bytes, 16 digits>.parquet``:
    a chunk whose bytes were damaged (overwritten, truncated, emptied) no
    longer matches its name, and is recomputed instead of used.
    """

    NAME = re.compile(r"chunk-(\d{8,})-([0-9a-f]{16})\.parquet")

    def __init__(self, output):
        self.output = Path(output)
        self.folder = self.output.with_name(self.output.name + ".partial")
        self.manifest = self.folder / "manifest.json"
        self._paths = {}  # chunk -> its file, as found or written by this process

    def exists(self):
        """Whether an unfinished sweep is here (a folder without a manifest or a
        chunk, as a kill between its creation and the manifest leaves, is not)."""
        return self.folder.is_dir() and (self.manifest.exists() or bool(self._files()))

    def read_manifest(self):
        return json.loads(self.manifest.read_text())

    def start(self, manifest):
        self.folder.mkdir(parents=True, exist_ok=True)
        with atomic_path(self.manifest) as tmp:
            tmp.write_text(json.dumps(manifest, indent=1))

    @property
    def assembling(self):
        """Where the output grows until it is complete."""
        return self.folder / "output.parquet.tmp"

    def _files(self):
        """chunk -> its checkpoint file, for every file named as one (a listing)."""
        found = {}
        for path in self.folder.glob("chunk-*.parquet"):
            match = self.NAME.fullmatch(path.name)
            if match:
                found[int(match.group(1))] = path
        self._paths = dict(found)
        return found

    def done(self):
        """Indices of the chunks on disk (not verified: :meth:`verify`)."""
        return set(self._files())

    def verify(self, chunk_rows):
        """Check every checkpoint's bytes and row count; remove the damaged.

        chunk_rows: a function, chunk -> the rows it must hold. Returns
        ``(good chunks, [(chunk, reason), ...])``.
        """
        good, damaged = set(), []
        for chunk, path in sorted(self._files().items()):
            try:
                table = self._read(path)
                if table.num_rows != chunk_rows(chunk):
                    raise DamagedCheckpoint(f"{table.num_rows} rows, not {chunk_rows(chunk)}")
                good.add(chunk)
            except (DamagedCheckpoint, OSError, pa.ArrowException) as exc:
                damaged.append((chunk, f"{path.name}: {exc}"))
                path.unlink(missing_ok=True)
                self._paths.pop(chunk, None)
        return good, damaged

    def write_chunk(self, chunk, table):
        buffer = io.BytesIO()
        pq.write_table(table, buffer)
        data = buffer.getvalue()
        digest = hashlib.sha256(data).hexdigest()[:16]
        path = self.folder / f"chunk-{chunk:08d}-{digest}.parquet"
        with atomic_path(path) as tmp:
            tmp.write_bytes(data)
        self._paths[chunk] = path

    def read_chunk(self, chunk, table_schema):
        # Known without a listing of the folder: one per chunk read back would
        # cost a large sweep's resume time quadratic in its chunks.
        path = self._paths.get(chunk) or self._files()[chunk]
        return self._read(path, table_schema)

    @staticmethod
    def _read(path, table_schema=None):
        data = path.read_bytes()
        named = Checkpoints.NAME.fullmatch(path.name)
        assert named is not None, path  # only files of a checkpoint's name are read
        expected = named.group(2)
        if hashlib.sha256(data).hexdigest()[:16] != expected:
            raise DamagedCheckpoint(
                f"its bytes ({len(data)}) are not those written (SHA-256 differs)"
            )
        return pq.read_table(pa.BufferReader(data), schema=table_schema)

    def remove(self):
        """Remove the folder: the files a sweep makes there, then the folder.

        Anything else someone put there is left, with the folder.
        """
        self._paths = {}
        if not self.folder.is_dir():
            return
        for path in self.folder.iterdir():
            if path.name == "manifest.json" or path.suffix in (".parquet", ".tmp"):
                path.unlink(missing_ok=True)
        try:
            self.folder.rmdir()
        except OSError:
            pass


def check_complete(path, rows, row_groups, config_hash):
    """Raise RuntimeError unless the Parquet file at ``path`` is the whole sweep.

    Read from its footer: the rows and row groups it must have, and the
    config hash in its metadata. Run before a file is renamed into place.
    """
    meta = pq.ParquetFile(path).metadata
    found = (meta.num_rows, meta.num_row_groups)
    held = (meta.metadata or {}).get((META_PREFIX + "config_hash").encode(), b"").decode()
    if found != (rows, row_groups) or held != config_hash:
        raise RuntimeError(
            f"the assembled file {path} holds {found[0]} rows in {found[1]} row groups of "
            f"config {held[:12]}, not {rows} in {row_groups} of {config_hash[:12]}"
        )


def add_metadata(path, extra):
    """Add ``spinup.*`` keys (str -> str) to a finished sweep file's metadata.

    The file is copied row group by row group beside itself with the keys
    added, checked like the sweep it is, and renamed into place: a reader
    sees the old file or the new one, and the rows keep their bytes.
    """
    source = pq.ParquetFile(path)
    try:
        file_schema = source.schema_arrow
        metadata = dict(file_schema.metadata or {})
        metadata.update({(META_PREFIX + k).encode(): v.encode() for k, v in extra.items()})
        held = metadata[(META_PREFIX + "config_hash").encode()].decode()
        with atomic_path(path) as tmp:
            new_schema = file_schema.with_metadata(metadata)
            with pq.ParquetWriter(tmp, new_schema, write_page_checksum=True) as writer:
                for group in range(source.num_row_groups):
                    table = source.read_row_group(group).replace_schema_metadata(metadata)
                    writer.write_table(table, row_group_size=max(table.num_rows, 1))
            check_complete(tmp, source.metadata.num_rows, source.num_row_groups, held)
    finally:
        source.close()
