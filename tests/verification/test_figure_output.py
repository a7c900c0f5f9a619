"""Figure writing: PNG at the requested dpi, pyplot figures closed, failures recorded."""

import struct

from verification.figure_output import write_figure, write_figures
from verification.registry import Registry


def _png_size(path):
    # PNG: 8-byte signature, then the IHDR chunk (length, type, width, height as uint32 BE)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_pyplot_figure_written_at_dpi_and_closed(tmp_path):
    import matplotlib.pyplot as plt

    reg = Registry()

    @reg.figure("fig9.3", title="pyplot-made")
    def made(fidelity):
        fig, ax = plt.subplots(figsize=(2, 1.5))
        ax.plot([0, 1], [1, 0])
        return fig

    before = set(plt.get_fignums())
    path = write_figure(reg.figures["fig9.3"], "quick", tmp_path / "figs", dpi=50)
    assert path == tmp_path / "figs" / "fig9.3.png"
    assert _png_size(path) == (100, 75)  # 2 in x 1.5 in at 50 dpi
    assert set(plt.get_fignums()) == before  # closed after writing


def test_write_figures_records_failures_and_goes_on(fake_registry, tmp_path):
    reg = Registry()

    @reg.figure("fig9.4", title="raises")
    def boom(fidelity):
        raise RuntimeError("no data")

    figs = [reg.figures["fig9.4"], fake_registry.figures["fig1.1"]]
    done = write_figures(figs, "quick", tmp_path)
    assert done[0].path is None and done[0].error == "raised RuntimeError: no data"
    assert done[1].path == tmp_path / "fig1.1.png" and done[1].error == ""
    assert _png_size(done[1].path) == (240, 240)  # fake fig1.1: 2 in x 2 in at default 120 dpi
