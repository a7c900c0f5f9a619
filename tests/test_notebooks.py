"""Execute every teaching notebook end to end (notebooks are tests, STYLE.md item 14).

Each ``notebooks/*.ipynb`` runs in a fresh ``python3`` kernel with the repository root as its
working directory; any cell error fails the test. The notebooks hold their own ``assert``
cells (computed numbers against the theory, explicit tolerances) and switch numpy to
``np.seterr(all="raise", under="ignore")``, so a floating-point warning in the library is an
error there too. The kernel gets ``MPLBACKEND=Agg`` (no display) and the repository root on
``PYTHONPATH``. Notebooks are stored without outputs; nothing is written back.
"""

import os
import time
from pathlib import Path

import nbclient  # the test extra installs these: a missing one is an error, not a skip
import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
#: Each notebook is written to run in under ~60 s on 2 cores; the timeout only guards hangs.
TIMEOUT_S = 600


def test_the_chapter_notebooks_exist():
    names = {p.name for p in NOTEBOOKS}
    assert {"ch2_simple_flows.ipynb", "ch4_sedimentation.ipynb",
            "ch5_suspension_theory.ipynb"} <= names, names


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_executes(path, monkeypatch):
    # The kernel is a child process: it inherits os.environ at start-up.
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(
        [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]))
    nb = nbformat.read(path, as_version=4)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), \
        f"{path.name} is stored with outputs: clear them before committing"
    client = nbclient.NotebookClient(nb, timeout=TIMEOUT_S, kernel_name="python3",
                                     resources={"metadata": {"path": str(ROOT)}})
    start = time.perf_counter()
    client.execute()       # raises CellExecutionError (with the cell and traceback) on error
    print(f"{path.name}: executed in {time.perf_counter() - start:.1f} s")
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors, errors
