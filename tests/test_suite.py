"""Suites (sim/suite.py) and the built-in compare: parsing (inheritance from a
campaign, the suite's own keys, errors naming the part), the same draws for every
variant, and a small compare (n = 12, 2 s flights) through the command line on a
LocalCluster: one row per part, draw and variant with controller_variant and
baseline_ndo, each row what flying it here gives, the table's figures against
pandas, the figures, resume and refusal."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from mrpquad.sim import campaign, cli, spec, store, suite

pd = pytest.importorskip("pandas")

#: the compare's laws: (controller_variant, baseline_ndo or None)
LAWS = [(0, None), (1, None), (2, 0), (2, 1), (3, 0), (3, 1)]


def test_compare_parses_with_every_law_in_every_part():
    s = suite.load("compare")
    assert s.name == "compare" and suite.suites()["compare"].name == "compare.toml"
    assert "compare" not in spec.campaigns()   # not a campaign of one scenario
    assert [p.name for p in s.parts] == ["paper", "paper-limited", "realistic", "so3", "wind"]
    for p in s.parts:
        assert p.spec.n == s.n == 200 and p.spec.seed == 0 and p.spec.transient == 10.0
        laws = [(int(v.values["controller_variant"][0]),
                 int(v.values["baseline_ndo"][0]) if "baseline_ndo" in v.values else None)
                for v in p.spec.variants]
        assert laws == LAWS
    by = {p.name: p.spec for p in s.parts}
    assert by["paper"].base.params["use_motor_limits"] == 0
    assert by["paper-limited"].base.params["use_motor_limits"] == 1
    # issue 11's vehicle: motor lag, drag, model error
    real = by["realistic"].flight(0).scenario.params
    assert real["tau_motor"] > 0 and real["mass_error"] > 0 and real["use_motor_limits"] == 1
    # so3 inherits the campaign so3: its scenario, duration, draws and special starts
    so3 = spec.load("so3")
    assert by["so3"].scenario == so3.scenario and by["so3"].duration == so3.duration
    assert by["so3"].fixed == so3.fixed and by["so3"].draws == so3.draws
    # the paper parts: the first draw is the paper's own wind
    f = by["paper"].flight(0)
    assert f.scenario.disturbance_args == {"force": [0.8, 1.0, 0.5], "frequency": 0.1}
    assert np.linalg.norm(by["paper"].flight(6 * 7).scenario.disturbance_args["force"]) == \
        pytest.approx(math.sqrt(0.8 ** 2 + 1 + 0.5 ** 2), rel=1e-12)
    # the wind sweep: a level start at rest, amplitude x1..x5 by draw
    for draw in range(10):
        sc = by["wind"].flight(6 * draw).scenario
        assert sc.start["sigma_1"] == sc.start["sigma_2"] == sc.start["omega_2"] == 0.0
        assert np.allclose(sc.disturbance_args["force"], (draw % 5 + 1) * np.array([0.8, 1, 0.5]))


def test_every_variant_flies_the_same_draws():
    s = suite.with_overrides(suite.load("compare"), n=20)
    for p in s.parts:
        variant_keys = {c for v in p.spec.variants for c in v.values}
        for draw in range(20):
            flights = [p.spec.flight(draw * 6 + vi) for vi in range(6)]
            base = {k: v for k, v in flights[0].columns.items() if k not in variant_keys}
            for f in flights[1:]:
                assert f.draw == draw and f.seed == flights[0].seed and f.label == flights[0].label
                assert {k: v for k, v in f.columns.items() if k not in variant_keys} == base
                assert f.scenario.start == flights[0].scenario.start
                assert f.scenario.disturbance_args == flights[0].scenario.disturbance_args


def _suite(text: str) -> suite.Suite:
    return suite.parse(text, name="t", where="t.toml")


VARIANTS = '[[variants]]\ncontroller_variant = 0\n[[variants]]\ncontroller_variant = 2\n'


@pytest.mark.parametrize("text, message", [
    ('n = 2\n' + VARIANTS + '[[parts]]\nname = "a"\nscenario = "paper"\nn = 3\n',
     "t.toml: parts[0] (a): n: given once for the whole suite"),
    ('n = 2\n[[parts]]\nname = "a"\nscenario = "paper"\n[[parts]]\nname = "a"\n'
     'scenario = "paper"\n', "t.toml: parts[1]: name: 'a' is already part 0's"),
    ('n = 2\n[[parts]]\nname = "a/b"\nscenario = "paper"\n', "name: expected a name"),
    ('n = 2\n[[parts]]\nname = "a"\ncampaign = "compare"\n', "is a suite itself"),
    ('n = 2\n[[parts]]\nname = "a"\ncampaign = "so4"\n', "neither a built-in campaign"),
    ('n = 2\n[[parts]]\nname = "a"\nscenario = "paper"\n[parts.draw]\n'
     'K_r = { dist = "uniform", low = 0.0, high = 3.0 }\n',
     "t.toml: parts[0] (a): draw.K_r.low: uniform reaches 0: K_r = 0.0 violates K_r > 0"),
    ('n = 2\nparts = []\n', "expected one or more [[parts]] tables"),
    ('n = 2\nscenario = "paper"\n[[parts]]\nname = "a"\nscenario = "paper"\n',
     "scenario: unknown key of a suite"),
])
def test_a_bad_suite_is_an_error_naming_the_part_and_key(text, message):
    with pytest.raises(spec.SpecError) as exc:
        _suite(text)
    assert message in str(exc.value), str(exc.value)


def test_a_part_adds_to_the_campaign_it_starts_from():
    s = _suite('n = 3\nseed = 4\ntolerance = 0.2\n' + VARIANTS +
               '[[parts]]\nname = "x"\ncampaign = "so3"\nduration = 2.0\n'
               '[parts.set]\nK_r = 6.0\n[parts.draw]\n'
               'omega = { dist = "isotropic", magnitude = 1.0 }\n')
    p = s.parts[0].spec
    assert (p.n, p.seed, p.tolerance, p.duration) == (3, 4, 0.2, 2.0)
    assert p.values == {"K_r": np.array([6.0])} or float(p.values["K_r"][0]) == 6.0
    so3 = spec.load("so3")
    assert [d.target.key for d in p.draws] == ["sigma", "omega"]
    assert p.draws[0] == so3.draws[0] and p.draws[1] != so3.draws[1]
    assert np.linalg.norm(p.draw(7)["omega"]) == pytest.approx(1.0)
    assert len(p.variants) == 2   # the suite's, not so3's


def test_a_small_compare_through_the_command_line(tmp_path, capsys):
    out = tmp_path / "cmp"
    args = ["campaign", "compare", "--n", "12", "--duration", "2", "--transient", "1",
            "--workers", "2", "--no-plots", "--out", str(out)]
    code = cli.main(args)
    text = capsys.readouterr()
    assert code == 0, text.err
    assert "campaign compare: 360 flights (360 flown now)" in text.out
    df = pd.read_parquet(out / "results.parquet")
    assert len(df) == 5 * 12 * 6 and list(df.columns[:2]) == ["part", "flight"]
    assert sorted(df.part.unique()) == ["paper", "paper-limited", "realistic", "so3", "wind"]
    # the law of each row: controller_variant, and baseline_ndo for the baselines
    for vi, (cv, ndo) in enumerate(LAWS):
        rows = df[df.variant == vi]
        assert (rows.controller_variant == cv).all()
        if ndo is None:
            assert rows.baseline_ndo.isna().all()
        else:
            assert (rows.baseline_ndo == ndo).all()
    # every variant the same draws in every part
    for part, g in df.groupby("part"):
        drawn = [c for c in g.columns if c.startswith(("disturbance.", "sigma_", "omega_"))
                 and g[c].notna().any()]
        assert drawn, part
        for draw, d in g.groupby("draw"):
            assert len(d) == 6 and (d[drawn].nunique() == 1).all(), (part, draw)
            assert d.sensor_seed.nunique() == 1
    # each part's folder is a campaign of its own with the same rows
    for part in df.part.unique():
        sub = pd.read_parquet(out / part / "results.parquet")
        assert len(sub) == 72 and sub.success.tolist() == \
            df[df.part == part].sort_values("flight").success.tolist()
    # a few rows are what flying them here gives (the workers run the same code)
    s = suite.with_overrides(suite.load("compare"), n=12, duration=2.0, transient=1.0)
    specs = {p.name: p.spec for p in s.parts}
    for r in df.sample(6, random_state=1).to_dict("records"):
        mine = campaign.fly_one(specs[r["part"]], int(r["flight"]), 60.0)
        for k, v in mine.items():
            if k in ("wall_s", "worker"):
                continue
            assert (v == r[k]) or (isinstance(v, float) and math.isnan(v) and math.isnan(r[k])), k
    # the table: its figures are the data's
    summ = json.loads((out / "summary.json").read_text())
    labels = [v["label"] for v in summ["variants"]]
    assert [v["controller_variant"] for v in summ["variants"]] == [c for c, _ in LAWS]
    report = (out / "report.md").read_text()
    for part in ["paper", "paper-limited", "realistic", "so3", "wind", "all parts"]:
        g = df if part == "all parts" else df[df.part == part]
        for vi, label in enumerate(labels):
            d = g[g.variant == vi]
            st = summ["parts"][part][label]
            k = int(d.success.sum())
            assert (st["flights"], st["successes"]) == (len(d), k)
            lo, hi = st["wilson95"]
            assert lo <= k / len(d) <= hi and 0 <= lo and hi <= 1
            assert st["height_lost_median"] == pytest.approx(d.height_lost.median())
            assert st["height_lost_max"] == pytest.approx(d.height_lost.max())
            assert st["tracking_rms_median"] == pytest.approx(d.tracking_rms.median())
            assert math.isfinite(st["tracking_rms_median"])
            assert st["saturation_share"] == pytest.approx(d.saturation_fraction.mean())
            assert st["upright_flights"] == int(d.upright_time.notna().sum())
            assert f"| {part} | {label} | {len(d)} | {100 * k / len(d):.1f} % [" in report
    # the motors: unlimited in the paper part, limited elsewhere; the realistic vehicle's
    # rows fly its motor lag
    assert (df[df.part == "paper"].saturation_fraction == 0).all()
    assert df[df.part == "realistic"].controller_variant.tolist() == \
        df[df.part == "paper"].controller_variant.tolist()
    # the figures overlaying the variants
    names = suite.write_figures(s, df.to_dict("records"), tmp_path / "fig")
    assert names == ["success.png", "height_lost_cdf.png", "tracking_rms_cdf.png",
                     "sweep_wind.png"]
    for n in names:
        assert (tmp_path / "fig" / n).stat().st_size > 10_000
    # again: nothing to fly; a changed suite is refused, writing nothing
    assert cli.main(args) == 0
    assert "360 flights (0 flown now)" in capsys.readouterr().out
    before = sorted(p.name for p in out.iterdir())
    assert cli.main(args[:-2] + ["--seed", "1", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "with other parts" in err, err
    assert sorted(p.name for p in out.iterdir()) == before


def test_a_new_part_extends_a_suite_folder_and_a_changed_one_is_refused(tmp_path):
    head = 'n = 2\nseed = 1\nduration = 0.5\n' + VARIANTS
    a = '[[parts]]\nname = "a"\nscenario = "hover-upside-down"\n'
    b = '[[parts]]\nname = "b"\nscenario = "paper"\n'
    out = tmp_path / "s"
    cl = campaign.connect(workers=1)
    try:
        first = suite.run(_suite(head + a), out, client=cl.client, progress=False,
                          report=False)
        assert first.flown == 4 and sorted(p.name for p in out.iterdir()) == \
            [".mrpquad-run.json", "a", "report.md", "results.parquet", "suite.json",
             "summary.json"]
        both = suite.run(_suite(head + a + b), out, client=cl.client, progress=False,
                         report=False)
        assert both.parts["a"].flown == 0 and both.parts["b"].flown == 4
        df = pd.read_parquet(out / "results.parquet")
        assert sorted(df.part.unique()) == ["a", "b"] and len(df) == 8
        with pytest.raises(store.FolderError, match="differs in a"):
            suite.run(_suite(head + a.replace("hover-upside-down", "paper") + b), out,
                      client=cl.client, progress=False, report=False)
    finally:
        cl.close()


def test_a_suite_value_the_variants_set_is_refused(tmp_path, capsys):
    out = tmp_path / "x"
    assert cli.main(["campaign", "compare", "--set", "controller_variant=1",
                     "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err == ("mrpquad: part paper: --set controller_variant: the campaign's variants "
                   "set it\n")
    assert not out.exists()


def test_campaign_list_names_the_suite(capsys):
    assert cli.main(["campaign", "--list"]) == 0
    text = capsys.readouterr().out
    assert "\ncompare " in text and "a suite: 5 parts (paper, paper-limited, realistic, so3, wind)" in text
