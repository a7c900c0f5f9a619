"""The thesis figures at quick fidelity: all registered, each draws data."""

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402

import verification  # noqa: E402
from verification.registry import REGISTRY, load  # noqa: E402

#: Figure ids are part of the contract (issues "Foundation", "Eigenproblems", chapter 5).
CONTRACT_FIGURES = {"fig2.5", "fig2.6", "fig2.7", "fig4.2", "fig4.3", "fig4.5", "fig4.6",
                    "fig2.12", "fig2.13", "fig2.14", "fig2.16", "fig2.17", "figA.1",
                    "fig4.8", "fig4.9", "fig4.10", "fig4.11", "fig4.12",
                    "fig5.1", "fig5.2", "fig5.3", "fig5.5", "fig5.6", "fig5.7", "fig5.8",
                    "fig5.9"}


@pytest.fixture(scope="module")
def registry():
    load(verification.claim_modules())
    return REGISTRY


def test_contract_figures_are_registered(registry):
    assert CONTRACT_FIGURES <= set(registry.figures)


@pytest.mark.parametrize("figure_id", sorted(CONTRACT_FIGURES))
def test_figures_render(registry, figure_id):
    fig = registry.figures[figure_id].func("quick")
    assert fig.axes and all(ax.has_data() for ax in fig.axes)
    matplotlib.pyplot.close(fig)
