"""The lecture notebook runs from top to bottom (nbclient), its own asserts included."""

import pytest

from conftest import EXAMPLES

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")


def test_lecture_notebook_executes():
    nb = nbformat.read(EXAMPLES / "python" / "lecture.ipynb", as_version=4)
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(EXAMPLES / "python")}})
    client.execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    # the figures were drawn
    assert sum(1 for o in outputs if "image/png" in o.get("data", {})) >= 4
