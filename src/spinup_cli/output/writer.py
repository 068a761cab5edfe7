"""Writing an output: the rows in grid order, a row group per chunk, and a time history."""

from pathlib import Path

from .files import new_file
from .schema import count_bottomed, count_failures


class GridOrderWriter:
    """Chunks in, in any order; each checkpointed at once, and appended to
    ``writer`` as a row group when every chunk before it is in.

    A chunk that comes before those ahead of it waits in memory, up to
    ``max_waiting`` of them (the few in flight); past that it is read back
    from its checkpoint when its turn comes, as are the chunks a resumed sweep
    finished earlier (``on_disk``).
    """

    def __init__(self, writer, checkpoints, table_schema, chunks, on_disk, max_waiting=64):
        # table_schema: the checkpoints' (the writer's adds the file metadata)
        self.writer, self.checkpoints = writer, checkpoints
        self.schema, self.chunks, self.max_waiting = table_schema, chunks, max_waiting
        self.waiting = dict.fromkeys(on_disk)  # chunk -> table, or None: on disk
        self.held = 0  # tables waiting in memory
        self.next = 0
        self.failures = 0
        self.bottomed = 0
        self._write_ready()  # a resumed sweep's leading chunks

    def add(self, chunk, table):
        self.checkpoints.write_chunk(chunk, table)
        if self.held < self.max_waiting:
            self.waiting[chunk] = table
            self.held += 1
        else:
            self.waiting[chunk] = None
        self._write_ready()

    def finish(self):
        """Raise unless every chunk was written (the file must not be renamed)."""
        if self.next != self.chunks:
            raise RuntimeError(f"chunk {self.next} of {self.chunks} never arrived")

    def _write_ready(self):
        while self.next in self.waiting:
            table = self.waiting.pop(self.next)
            if table is None:
                table = self.checkpoints.read_chunk(self.next, self.schema)
            else:
                self.held -= 1
            self.failures += count_failures(table)
            self.bottomed += count_bottomed(table)
            self.writer.write_table(
                table.replace_schema_metadata(self.writer.schema.metadata),
                row_group_size=max(table.num_rows, 1),
            )
            self.next += 1


def write_history(frame, path):
    """A landing's time history, as Parquet or CSV by the file's suffix
    (:func:`~.files.new_file`: whole or not at all)."""
    with new_file(path) as tmp:
        if Path(path).suffix.lower() == ".csv":
            frame.to_csv(tmp, index=False)
        else:
            frame.to_parquet(tmp, index=False)
