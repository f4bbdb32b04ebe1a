"""pneuma.freqresp() measures what `pneuma freqresp` measures: the same curves and summary."""
import json
import numpy as np

import pneuma
from conftest import pneuma_cli

GRAPH = """tick: 1ms
blocks:
  lp1: {type: basic.lowpass, params: {tau: 50ms}, inputs: {u: fb.y}}
  lp2: {type: basic.lowpass, params: {tau: 50ms}, inputs: {u: lp1.y}}
  fb: {type: basic.gain, params: {k: -50}, inputs: {u: lp2.y}}
"""


def test_freqresp_gives_the_commands_curves_and_summary(tmp_path):
    g = tmp_path / "loop.yaml"
    g.write_text(GRAPH)
    curves, summary = pneuma.freqresp(g, "lp1.u", 0.2, (0.5, 200), measure=["lp2.y"], lines=25, periods=4, start=0.5)
    assert list(curves) == ["L", "S", "T", "lp2.y/d"]
    L = curves["L"]
    # L = 50 (1 - a)^2 / (z - a)^2, a = exp(-T/tau): the blocks' exact discrete model
    z = np.exp(2j * np.pi * L["f_hz"] * 1e-3)
    a = np.exp(-1e-3 / 0.05)
    model = 50 * (1 - a) ** 2 / (z - a) ** 2
    ok = L["coherence"] > 0.99
    assert ok.sum() >= 20
    assert np.allclose(np.abs(L["h"][ok]) / np.abs(model[ok]), 1, atol=0.01)
    assert np.allclose(np.angle(L["h"][ok] / model[ok], deg=True), 0, atol=1.0)
    out = tmp_path / "cli"
    pneuma_cli("freqresp", g, "--inject", "lp1.u", "--measure", "lp2.y", "--amplitude", "0.2", "--band", "0.5Hz:200Hz",
               "--lines", "25", "--periods", "4", "--start", "0.5s", "--no-figure", "--out", out)
    cli = json.loads((out / "freqresp.json").read_text())
    assert summary["loop_gain"]["phase_margin_deg"] == cli["loop_gain"]["phase_margin_deg"]
    assert summary["overrides"] == cli["overrides"]
