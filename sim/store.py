"""A campaign's folder: ``results.parquet`` written incrementally, resumable.

Layout of ``DIR``:

* ``campaign.json``: what this folder is (written first): the spec, its
  identity, the sessions that flew into it (versions, flights, wall time);
* ``parts/part-NNNNNN.parquet``: the rows flown since the last consolidation,
  each part written to a temporary name and renamed (a crash loses at most the
  rows not yet flushed, a few seconds' worth, never a part's content);
* ``results.parquet``: every row, one per flight, sorted by flight id,
  rewritten (temporary name, rename) from itself and the parts at each
  consolidation (every :data:`CONSOLIDATE_S` seconds and at the end), after
  which the parts it took in are removed;
* ``summary.json``, ``report.md``, ``figures/``: written at the end;
* ``.mrpquad-run.json``: the marker of every command's run folder
  (:mod:`sim.runfolder`), listing what a campaign folder holds.

Resuming reads ``results.parquet`` and the parts (a row in both is kept
once): the flights already there are not flown again.  The spec of a folder
can be extended by a larger ``n`` (its identity, :meth:`CampaignSpec.identity`,
unchanged), never changed: a changed spec needs a new folder.
"""
from __future__ import annotations

import json
import os
import time
from pathlib import Path

from .outcome import COLUMNS as OUTCOME_COLUMNS

#: the marker of a campaign folder (``campaign.json``'s ``"mrpquad"`` entry)
MARKER = "campaign"
#: seconds between part files while flights complete
FLUSH_S = 2.0
#: rows that force a part file sooner
FLUSH_ROWS = 2000
#: seconds between consolidations of results.parquet
CONSOLIDATE_S = 60.0
#: the spec in the metadata of results.parquet
META_KEY = b"mrpquad.campaign"


class FolderError(ValueError):
    """``--out`` cannot hold this campaign (a changed spec, another command's
    run); the message says why."""


#: the columns that every campaign has before the drawn ones, and after them
HEAD = [("flight", int), ("draw", int), ("variant", int), ("variant_label", str),
        ("label", str), ("seed", int), ("sensor_seed", int), ("controller_variant", int)]
TAIL = [("wall_s", float), ("worker", str)]


def columns(spec) -> list[tuple[str, type]]:
    """Every column of a campaign's results, in order, with its type."""
    drawn = [(c, float) for c in spec.drawn_columns if c != "controller_variant"]
    return HEAD + drawn + OUTCOME_COLUMNS + TAIL


#: what a campaign folder may hold (the run-folder marker lists them: anything
#: else in the folder is a user's, and the folder is no longer only mrpquad's)
ENTRIES = ("campaign.json", "parts", "results.parquet", "summary.json", "report.md",
           "figures", ".campaign.json.tmp", ".results.parquet.tmp", ".summary.json.tmp",
           ".mrpquad-run.json.tmp")


def check_out_folder(out: Path) -> str:
    """What ``out`` is: ``"new"`` (absent or empty) or ``"campaign"`` (a campaign
    folder that holds nothing else).  The shared rule of the commands that write
    (:func:`sim.runfolder.check`: never a folder of a user's files, never one
    into which a user put a file) refuses the rest with
    :class:`sim.runfolder.OutFolderError`; a campaign resumes its own folders
    only, so the run of another command is refused too (:class:`FolderError`)."""
    from . import runfolder
    out = runfolder.check(out)
    if not out.is_dir() or not any(out.iterdir()):
        return "new"
    marker = runfolder.read_marker(out)
    command = (marker or {}).get("command")
    if command != MARKER or not (out / "campaign.json").is_file():
        raise FolderError(f"--out {out} is a run of `mrpquad {command}`, not a "
                          f"campaign: a campaign resumes only its own folders; give another")
    return "campaign"


class ResultStore:
    """The rows of one campaign folder (see the module docstring)."""

    def __init__(self, folder: Path, spec) -> None:
        import pyarrow as pa
        self.folder = Path(folder)
        self.spec = spec
        self.columns = columns(spec)
        types = {int: pa.int64(), float: pa.float64(), str: pa.string(), bool: pa.bool_()}
        self.schema = pa.schema([(n, types[t]) for n, t in self.columns],
                                metadata={META_KEY: spec.to_json().encode()})
        self._buffer: list[dict] = []
        self._last_flush = time.monotonic()
        self._last_consolidation = time.monotonic()
        self.rows: dict[int, dict] = {}

    # ---- the folder ------------------------------------------------------
    @property
    def marker(self) -> Path:
        return self.folder / "campaign.json"

    @property
    def parts(self) -> Path:
        return self.folder / "parts"

    @property
    def results(self) -> Path:
        return self.folder / "results.parquet"

    def read_marker(self) -> dict:
        return json.loads(self.marker.read_text())

    def check_resume(self) -> dict:
        """The folder's campaign.json when its spec has this spec's identity;
        else :class:`FolderError` naming what differs."""
        data = self.read_marker()
        old, new = data.get("identity", {}), self.spec.identity()
        if old != new:
            diff = sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k))
            raise FolderError(f"{self.folder} holds campaign {data.get('name')!r} with another "
                              f"spec (differs in {', '.join(diff)}); give a new --out, or the "
                              f"same spec to resume it")
        return data

    def open(self, session: dict) -> None:
        """Create the folder (or take up an existing campaign of this spec) and
        record the session; load the rows already flown."""
        from . import runfolder
        from .output import json_safe
        self.folder.mkdir(parents=True, exist_ok=True)
        if self.marker.is_file():
            data = self.check_resume()
        else:
            data = {"mrpquad": MARKER, "name": self.spec.name, "identity": self.spec.identity(),
                    "sessions": []}
            # the run-folder marker: this folder is mrpquad's, with these entries
            self._write_json(self.folder / runfolder.MARKER,
                             {"format": runfolder.MARKER_FORMAT, "command": MARKER,
                              "entries": list(ENTRIES)})
        data["spec"] = self.spec.as_dict()
        data["n"] = max(int(data.get("n", 0)), self.spec.n)
        data["sessions"].append(session)
        self._write_json(self.marker, json_safe(data))
        for tmp in self.parts.glob(".part-*.tmp") if self.parts.is_dir() else []:
            tmp.unlink()  # a part that a crash left half-written (its rows are lost)
        self.rows = self.load()

    def _write_json(self, path: Path, data: dict) -> None:
        tmp = path.with_name(f".{path.name}.tmp")
        tmp.write_text(json.dumps(data, indent=1) + "\n")
        os.replace(tmp, path)

    def update_session(self, **values) -> None:
        from .output import json_safe
        data = self.read_marker()
        data["sessions"][-1].update(json_safe(values))
        self._write_json(self.marker, data)

    def load(self) -> dict[int, dict]:
        """The rows in the folder (results.parquet and the parts), by flight id."""
        import pyarrow.parquet as pq
        rows: dict[int, dict] = {}
        files = ([self.results] if self.results.is_file() else [])
        files += sorted(self.parts.glob("part-*.parquet")) if self.parts.is_dir() else []
        names = [n for n, _ in self.columns]
        for f in files:
            tab = pq.read_table(f)
            for r in tab.to_pylist():
                rows.setdefault(int(r["flight"]), {n: r.get(n) for n in names})
        return rows

    # ---- rows ------------------------------------------------------------
    @property
    def done(self) -> set[int]:
        return set(self.rows)

    def add(self, row: dict) -> None:
        """A flight's row (kept once: a flight already stored is not replaced)."""
        fid = int(row["flight"])
        if fid in self.rows:
            return
        self.rows[fid] = row
        self._buffer.append(row)
        now = time.monotonic()
        if len(self._buffer) >= FLUSH_ROWS or now - self._last_flush >= FLUSH_S:
            self.flush()
        if now - self._last_consolidation >= CONSOLIDATE_S:
            self.consolidate()

    def _table(self, rows: list[dict]):
        import pyarrow as pa
        cols = {n: [r.get(n) for r in rows] for n, _ in self.columns}
        return pa.Table.from_pydict(cols, schema=self.schema)

    def flush(self) -> None:
        """Write the buffered rows as one new part file."""
        import pyarrow.parquet as pq
        self._last_flush = time.monotonic()
        if not self._buffer:
            return
        self.parts.mkdir(exist_ok=True)
        k = 1 + max((int(p.stem.split("-")[1]) for p in self.parts.glob("part-*.parquet")),
                    default=-1)
        path = self.parts / f"part-{k:06d}.parquet"
        tmp = self.parts / f".part-{k:06d}.tmp"
        pq.write_table(self._table(self._buffer), tmp)
        os.replace(tmp, path)
        self._buffer = []

    def consolidate(self) -> Path:
        """Rewrite results.parquet from every row and remove the parts."""
        import pyarrow.parquet as pq
        self.flush()
        self._last_consolidation = time.monotonic()
        parts = sorted(self.parts.glob("part-*.parquet")) if self.parts.is_dir() else []
        tmp = self.folder / ".results.parquet.tmp"
        pq.write_table(self.table(), tmp)
        os.replace(tmp, self.results)
        for p in parts:
            p.unlink()
        if self.parts.is_dir() and not any(self.parts.iterdir()):
            self.parts.rmdir()
        return self.results

    def table(self):
        """Every row as a ``pyarrow.Table``, sorted by flight id."""
        return self._table([self.rows[k] for k in sorted(self.rows)])
