"""The CLI's Parquet tables read by pyarrow and polars: ``phugoid sweep -o FILE.parquet`` and
``phugoid response -o FILE.parquet`` have the CSV output's columns with their types (float64, bool, the status
as a dictionary-encoded string, from the Arrow schema the CLI writes under ``ARROW:schema``), the same values
bit for bit (nulls where the CSV cell is empty) and the CSV's ``#`` lines and units in the file's key-value
metadata.

Uses the CLI binary (``conftest.phugoid_cli``); ``scripts/test-all`` builds it and requires it.
"""

from __future__ import annotations

import base64
import json
import os
import runpy
import subprocess
from pathlib import Path

import numpy as np
import pytest

pd = pytest.importorskip("pandas")
pa = pytest.importorskip("pyarrow")
pq = pytest.importorskip("pyarrow.parquet")
pl = pytest.importorskip("polars")

from conftest import phugoid_cli  # noqa: E402

#: A two-parameter grid reaching statically unstable points: real pairs, methods that do not apply (nulls).
SWEEP = ["sweep", "--param", "cm_alpha", "--from", "-0.8", "--to", "0.05", "--steps", "9",
         "--param", "airspeed", "--from", "20", "--to", "80", "--steps", "7", "-q"]
RESPONSE = ["response", "--samples", "401", "--initial", "q=0.01", "--methods", "classic,phillips"]


def run(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    exe = phugoid_cli()
    if exe is None:
        pytest.skip("the phugoid CLI is not built (cargo build -p phugoid-cli)")
    return subprocess.run([str(exe), *args], cwd=cwd, capture_output=True, text=True)


def both(args: list[str], tmp_path: Path) -> tuple[Path, Path]:
    """The same command written as CSV and as Parquet."""
    for name in ("t.csv", "t.parquet"):
        out = run([*args, "-o", name], tmp_path)
        assert out.returncode == 0, out.stderr
    return tmp_path / "t.csv", tmp_path / "t.parquet"


def csv_comments(path: Path) -> list[str]:
    lines = []
    for line in path.read_text().splitlines():
        if not line.startswith("#"):
            break
        lines.append(line[2:])
    return lines


def read_csv(path: Path) -> pd.DataFrame:
    # Cells as text: numbers are parsed by float() (correctly rounded), so equal text means equal bits.
    return pd.read_csv(path, comment="#", keep_default_na=False, dtype=str)


def assert_floats_equal(csv_cells: pd.Series, values: np.ndarray, name: str) -> None:
    """CSV text against float64 values: empty where NaN (null), else the same bits."""
    expected = np.array([float(c) if c != "" else np.nan for c in csv_cells], dtype=np.float64)
    assert values.dtype == np.float64, name
    assert np.array_equal(np.isnan(expected), np.isnan(values)), name
    ok = ~np.isnan(expected)
    assert np.array_equal(expected[ok].view(np.uint64), values[ok].view(np.uint64)), name


def assert_metadata(csv_path: Path, table: pa.Table) -> None:
    md = {k.decode(): v.decode() for k, v in (table.schema.metadata or {}).items()}
    comments = csv_comments(csv_path)
    units_line = next(c for c in comments if c.startswith("units: "))
    assert md["phugoid.header"].split("\n") == [c for c in comments if not c.startswith("units: ")]
    units = json.loads(md["phugoid.units"])
    for item in units_line.removeprefix("units: ").split(", "):
        name, unit = item.split(" [", 1)
        assert units[name] == unit.rstrip("]"), name
    columns = json.loads(md["phugoid.columns"])
    assert [c["name"] for c in columns] == table.column_names


def assert_arrow_schema(path: Path, table: pa.Table) -> None:
    """The ``ARROW:schema`` entry is an Arrow IPC schema message that pyarrow's own IPC reader parses, with the
    table's fields (names, types, all nullable) and the file's other key-value entries as its metadata;
    pyarrow hides the entry itself from the schema's metadata."""
    md = pq.read_metadata(path).metadata
    raw = base64.b64decode(md[b"ARROW:schema"], validate=True)
    schema = pa.ipc.read_schema(pa.py_buffer(raw))
    assert schema.names == table.column_names
    assert all(f.nullable for f in schema)
    assert schema.remove_metadata().equals(table.schema.remove_metadata())
    assert schema.metadata == table.schema.metadata == {k: v for k, v in md.items() if k != b"ARROW:schema"}


def test_a_sweep_as_parquet_has_typed_columns_equal_to_the_csv(tmp_path: Path) -> None:
    csv_path, pq_path = both(SWEEP, tmp_path)
    frame = read_csv(csv_path)
    table = pq.read_table(pq_path)
    assert table.column_names == list(frame.columns)
    assert table.num_rows == len(frame) == 63
    kinds = {}
    for name in table.column_names:
        t = table.schema.field(name).type
        column = table.column(name)
        if name.endswith("_status"):
            assert t == pa.dictionary(pa.int32(), pa.string()), t
            assert column.to_pylist() == list(frame[name])
            kinds[name] = "status"
        elif pa.types.is_boolean(t):
            cells = [None if c == "" else c == "true" for c in frame[name]]
            assert column.to_pylist() == cells, name
            assert set(frame[name]) <= {"true", "false", ""}, name
            kinds[name] = "bool"
        else:
            assert pa.types.is_float64(t), (name, t)
            assert_floats_equal(frame[name], column.to_numpy(zero_copy_only=False), name)
            kinds[name] = "float"
    assert kinds["exact_oscillatory"] == kinds["classic_divergent"] == "bool"
    assert kinds["exact_re"] == "float"
    # Nulls are exercised: real pairs (empty _re) and a method that does not apply.
    assert table.column("exact_re").null_count > 0
    assert "not_applicable" in table.column("phillips_quadratic_status").to_pylist()
    assert_metadata(csv_path, table)
    assert_arrow_schema(pq_path, table)

    # polars reads the same file with the same types and values, the statuses as categories.
    df = pl.read_parquet(pq_path)
    assert df.columns == table.column_names
    assert df.schema["exact_re"] == pl.Float64
    assert df.schema["exact_oscillatory"] == pl.Boolean
    assert df.schema["exact_status"] == pl.Categorical
    for name in table.column_names:
        assert df[name].to_list() == table.column(name).to_pylist(), name

    # pandas through pyarrow: NaN where the CSV is empty.
    pdf = pd.read_parquet(pq_path)
    assert_floats_equal(frame["exact_real_root_1"], pdf["exact_real_root_1"].to_numpy(), "exact_real_root_1")


def test_every_float_column_has_statistics_that_pyarrow_reads(tmp_path: Path) -> None:
    """Row-group min/max of every DOUBLE column, readable by pyarrow, equal to the column's own extremes:
    what lets a reader skip row groups (``filters=``, polars' predicates). Float columns in the
    IEEE_754_TOTAL_ORDER column order (the parquet crate from 60 on) are statistics pyarrow 26 ignores
    (``has_min_max`` false), and a footer polars 1.x cannot read at all."""
    out = run([*SWEEP, "-o", "t.parquet"], tmp_path)
    assert out.returncode == 0, out.stderr
    f = pq.ParquetFile(tmp_path / "t.parquet")
    table = f.read()
    checked = 0
    for g in range(f.metadata.num_row_groups):
        group = f.read_row_group(g)
        for k in range(f.metadata.num_columns):
            column = f.metadata.row_group(g).column(k)
            if column.physical_type != "DOUBLE":
                continue
            values = group.column(column.path_in_schema).drop_null().to_numpy()
            stats = column.statistics
            assert stats is not None and stats.null_count == group.column(k).null_count, column.path_in_schema
            if values.size == 0:
                continue
            assert stats.has_min_max, column.path_in_schema
            # (Compared as numbers: the zeros' signs in statistics follow the format's rule, not the data.)
            assert stats.min == values.min() and stats.max == values.max(), column.path_in_schema
            checked += 1
    assert checked >= 20, f"{checked} DOUBLE columns with values in {table.num_columns}"


def test_a_response_as_parquet_is_the_csv_bit_for_bit(tmp_path: Path) -> None:
    csv_path, pq_path = both(RESPONSE, tmp_path)
    frame = read_csv(csv_path)
    table = pq.read_table(pq_path)
    assert table.column_names == list(frame.columns)
    assert "classic_airspeed_m_s" in table.column_names
    for name in table.column_names:
        assert pa.types.is_float64(table.schema.field(name).type), name
        assert_floats_equal(frame[name], table.column(name).to_numpy(zero_copy_only=False), name)
    assert_metadata(csv_path, table)
    assert_arrow_schema(pq_path, table)
    df = pl.read_parquet(pq_path)
    assert all(t == pl.Float64 for t in df.schema.values())
    assert np.array_equal(df["t_s"].to_numpy(), table.column("t_s").to_numpy())


def test_a_bad_output_path_exits_2_and_writes_nothing(tmp_path: Path) -> None:
    out = run([*RESPONSE, "-o", "missing/r.parquet"], tmp_path)
    assert out.returncode == 2
    assert "cannot write missing/r.parquet" in out.stderr
    assert list(tmp_path.iterdir()) == []


def test_the_example_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    exe = phugoid_cli()
    if exe is None:
        pytest.skip("the phugoid CLI is not built (cargo build -p phugoid-cli)")
    example = Path(__file__).resolve().parents[2] / "examples" / "parquet_sweep.py"
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("PHUGOID_CLI", os.fspath(exe))
    ns = runpy.run_path(str(example), run_name="__main__")
    assert len(ns["frame"]) == 40 and ns["lazy"].columns == ["classic", "phillips"]
    # The paper's point, from the file: Eq. (34) tracks the exact period far better than Eqs. (11)-(12).
    assert ns["lazy"]["phillips"][0] < 0.1 * ns["lazy"]["classic"][0]


def test_batch_reads_a_pyarrow_table_and_writes_parquet_like_its_csv(tmp_path: Path) -> None:
    from conftest import PAPER, PAPER_CD_OVER_CL, generated_airplanes

    n = 40
    columns = {"label": [f"airplane {i}" if i % 7 else None for i in range(n)], "id": np.arange(n, dtype=np.int32)}
    columns.update(generated_airplanes(n))
    cdcl = np.full(n, PAPER_CD_OVER_CL)
    columns["cd_over_cl"] = [None if i % 5 == 0 else v for i, v in enumerate(cdcl)]
    table = pa.table(columns)
    assert set(PAPER) <= set(table.column_names)
    # Small row groups: the CLI reads across them.
    pq.write_table(table, tmp_path / "t.parquet", row_group_size=16)
    table.to_pandas().to_csv(tmp_path / "t.csv", index=False)
    for args in (["t.csv", "-o", "a.csv"], ["t.parquet", "-o", "b.parquet"], ["t.parquet", "-o", "c.csv"]):
        out = run(["batch", *args, "-q"], tmp_path)
        assert out.returncode == 0, out.stderr
    expected = read_csv(tmp_path / "a.csv")
    got = pq.read_table(tmp_path / "b.parquet")
    assert got.column_names == list(expected.columns)
    assert got.schema.field("id").type == pa.int64()
    assert pa.types.is_string(got.schema.field("label").type)
    assert got.column("label").null_count == table.column("label").null_count > 0
    assert pa.types.is_float64(got.schema.field("rx").type)
    assert np.array_equal(got.column("rx").to_numpy(), table.column("rx").to_numpy())
    results = [c for c in got.column_names if c.endswith(("_re", "_im"))]
    assert len(results) >= 14
    for name in results:
        assert_floats_equal(expected[name], got.column(name).to_numpy(zero_copy_only=False), name)
    for name in ("exact_oscillatory", "exact_divergent"):
        assert pa.types.is_boolean(got.schema.field(name).type)
        assert got.column(name).to_pylist() == [None if c == "" else c == "true" for c in expected[name]]
    # Parquet in, CSV out: the same results as the CSV input.
    again = read_csv(tmp_path / "c.csv")
    for name in results:
        assert list(again[name]) == list(expected[name]), name
    assert_arrow_schema(tmp_path / "b.parquet", got)
    assert pl.read_parquet(tmp_path / "b.parquet").schema["id"] == pl.Int64
