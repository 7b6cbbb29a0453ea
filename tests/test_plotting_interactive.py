"""Tests of topotrack.plotting.interactive: the slider redraws, headless draws the default once."""

import matplotlib

matplotlib.use("Agg")

import IPython.display  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from topotrack.plotting.interactive import png_bytes, slider_figure  # noqa: E402


def _drawer(calls):
    def draw(a):
        calls.append(a)
        fig, ax = plt.subplots(figsize=(2, 2))
        ax.plot([0, 1], [0, a])
        return fig

    return draw


def test_headless_draws_only_the_default_value():
    calls = []
    fig = slider_figure(_drawer(calls), [0.5, 1.0, 2.0], value=1.0, show=False)
    assert calls == [1.0]
    assert list(fig.axes[0].lines[0].get_ydata()) == [0, 1.0]
    assert not plt.fignum_exists(fig.number)  # closed: the notebook does not show it twice
    assert png_bytes(fig).startswith(b"\x89PNG")


def test_moving_the_slider_redraws_the_figure_in_the_same_output(monkeypatch):
    shown, updates = [], []

    class Handle:
        def update(self, obj):
            updates.append(obj)

    def display(obj, display_id=None):
        shown.append(obj)
        return Handle() if display_id else None

    monkeypatch.setattr(IPython.display, "display", display)
    before = plt.get_fignums()
    calls = []
    slider_figure(_drawer(calls), [0.5, 1.0, 2.0], value=1.0, description="noise",
                  units="MPH", show=True)
    slider, image = shown
    assert [label for label, _ in slider.options] == ["0.5 MPH", "1 MPH", "2 MPH"]
    assert slider.value == 1.0 and not slider.continuous_update
    assert isinstance(image, IPython.display.Image) and calls == [1.0]
    slider.value = 2.0
    assert calls == [1.0, 2.0] and len(updates) == 1
    assert updates[0].data.startswith(b"\x89PNG") and updates[0].data != image.data
    assert plt.get_fignums() == before  # every figure it drew is closed


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({"values": [], "value": 1}, "values must be a non-empty sequence"),
     ({"values": [1, 2], "value": 3}, r"value must be one of values \[1, 2\]; got 3"),
     ({"values": "ab", "value": "a"}, "values must be a non-empty sequence")],
)
def test_bad_arguments_name_the_parameter(kwargs, match):
    with pytest.raises(ValueError, match=match):
        slider_figure(_drawer([]), **kwargs)
    with pytest.raises(TypeError, match="draw must be a function"):
        slider_figure(None, [1], value=1)
