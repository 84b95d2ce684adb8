"""Campaign specs (sim/spec.py) and flight outcomes (sim/outcome.py), no cluster:
the built-in campaigns, the distributions against their definitions, draws that
do not depend on n, malformed specs named by line and key, bounds checked
before any flight, the command line's overrides; tilt, attitude error and the
Wilson interval against independent references; the outcome of real flights."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import optimize, stats
from scipy.spatial.transform import Rotation

from mrpquad.sim import campaign, campaign_report, flight, outcome, robustness, spec

HOVER = 'scenario = "hover-upside-down"\n'


def _parse(text: str, n: int = 2000) -> spec.CampaignSpec:
    return spec.parse(text, name="t", where="t.toml")


def _draws(s: spec.CampaignSpec, key: str, n: int) -> np.ndarray:
    return np.array([s.draw(i)[key] for i in range(n)])


# --------------------------------------------------------------- built-ins
def test_the_built_in_campaigns_parse_and_so3_keeps_the_special_starts():
    names = spec.campaigns()
    assert {"so3", "disturbance"} <= set(names)
    for name in names:
        s = spec.load(name)
        assert s.n >= 1 and s.description
        f = s.flight(len(s.fixed) + 1)
        assert f.label == spec.RANDOM_LABEL and f.scenario.duration > 0
    so3 = spec.load("so3")
    labels = [lab for _, _, lab in robustness.special_starts()]
    assert labels[0] == "inverted about x, at rest" and len(labels) == 6
    for i, (sigma, omega, label) in enumerate(robustness.special_starts()):
        f = so3.flight(i)
        assert f.label == label
        assert [f.scenario.start[f"sigma_{j}"] for j in "123"] == list(sigma)
        assert [f.scenario.start[f"omega_{j}"] for j in "123"] == list(omega)
    # hover at the base scenario's setpoint, no wind, true attitude by default
    f = so3.flight(100)
    assert f.scenario.reference == "hover" and f.scenario.disturbance == "none"
    assert f.scenario.params["attitude_source"] == 0 and not f.estimator
    assert spec.with_overrides(so3, estimator=True).flight(100).scenario.params[
        "attitude_source"] == 1


def test_draws_do_not_depend_on_n_nor_on_the_other_values():
    s = spec.load("so3")
    small, large = spec.with_overrides(s, n=10), spec.with_overrides(s, n=1000)
    for i in (0, 5, 6, 9):
        assert small.flight(i).columns == large.flight(i).columns
        assert small.flight(i).seed == large.flight(i).seed
    # adding a drawn parameter leaves the attitude draws as they were
    more = _parse(open(spec.campaigns()["so3"]).read()
                  + '\n[draw.K_r]\ndist = "uniform"\nlow = 4.0\nhigh = 6.0\n')
    assert more.draw(17)["sigma"].tolist() == s.draw(17)["sigma"].tolist()
    assert 4.0 <= more.draw(17)["K_r"][0] <= 6.0
    # another seed, other draws
    assert spec.with_overrides(s, seed=1).draw(17)["sigma"].tolist() != \
        s.draw(17)["sigma"].tolist()


def test_uniform_so3_is_uniform_over_the_rotations():
    # the rotation angle of a uniform rotation has density (1 - cos a) / pi on [0, pi]
    s = _parse(HOVER + '[draw]\nsigma = { dist = "uniform_so3" }\n')
    sig = _draws(s, "sigma", 3000)
    assert np.all(np.sum(sig * sig, axis=1) <= 1 + 1e-12)   # the MRP set with |sigma| <= 1
    angle = Rotation.from_mrp(sig).magnitude()
    cdf = lambda a: (a - np.sin(a)) / np.pi  # noqa: E731
    assert stats.kstest(angle, cdf).pvalue > 1e-3
    # and the axes are isotropic: the body z axis is uniform on the sphere
    z = Rotation.from_mrp(sig).apply([0, 0, 1])
    assert stats.kstest(z[:, 2], stats.uniform(-1, 2).cdf).pvalue > 1e-3


def test_isotropic_uniform_truncated_normal_choice_and_grid():
    s = _parse(HOVER + "[draw]\n"
               'omega = { dist = "isotropic", magnitude = { dist = "uniform", low = 1.0, '
               'high = 3.0 } }\n'
               'K_r = { dist = "normal", mean = 5.0, std = 1.0, low = 4.0, high = 7.0 }\n'
               'Q_r = { dist = "choice", values = [1.0, 2.0, 4.0], weights = [1, 1, 2] }\n'
               'L = { dist = "grid", low = 5.0, high = 15.0, num = 3 }\n'
               'K_I = { dist = "grid", values = [0.001, 0.002] }\n'
               'p_z = { dist = "uniform", low = 9.0, high = 11.0 }\n')
    n = 3000
    w = _draws(s, "omega", n)
    mag = np.linalg.norm(w, axis=1)
    assert stats.kstest(mag, stats.uniform(1, 2).cdf).pvalue > 1e-3
    assert stats.kstest((w / mag[:, None])[:, 0], stats.uniform(-1, 2).cdf).pvalue > 1e-3
    k = _draws(s, "K_r", n)[:, 0]
    ref = stats.truncnorm((4 - 5) / 1, (7 - 5) / 1, loc=5, scale=1)
    assert k.min() >= 4 and k.max() <= 7 and stats.kstest(k, ref.cdf).pvalue > 1e-3
    q = _draws(s, "Q_r", n)[:, 0]
    assert abs(np.mean(q == 4.0) - 0.5) < 0.03 and set(q) == {1.0, 2.0, 4.0}
    # grids cross in the order written: L changes fastest, K_I every 3 draws
    L = _draws(s, "L", 12)[:, 0]
    KI = _draws(s, "K_I", 12)[:, 0]
    assert L.tolist() == [5.0, 10.0, 15.0] * 4
    assert KI.tolist() == [0.001] * 3 + [0.002] * 3 + [0.001] * 3 + [0.002] * 3
    assert s.flight(7).scenario.start["p_z"] == pytest.approx(s.draw(7)["p_z"][0])


def test_variants_cross_every_draw_with_the_same_values_and_noise():
    s = _parse(HOVER + '[draw]\nsigma = { dist = "uniform_so3" }\n'
               '[variants]\ncontroller_variant = [0, 1]\nuse_motor_limits = [0, 1]\n')
    assert s.flights == 4 * s.n and len(s.variants) == 4
    flights = [s.flight(fid) for fid in s.flight_ids(3)]
    for d in range(3):
        same = [f for f in flights if f.draw == d]
        assert {f.variant for f in same} == {0, 1, 2, 3}
        assert len({tuple(f.columns[f"sigma_{i}"] for i in "123") for f in same}) == 1
        assert len({f.seed for f in same}) == 1
    f = s.flight(6)  # draw 1, variant 2
    assert (f.draw, f.variant) == (1, 2)
    assert f.scenario.params["controller_variant"] == 1 and \
        f.scenario.params["use_motor_limits"] == 0
    assert f.variant_label == "controller_variant=1, use_motor_limits=0"


# --------------------------------------------------------------- bad specs
BAD = [
    ('n = 5\n[draw]\nm = { dist = "uniform", low = 0.1 high = 0.5 }\n',
     "(at line 4, column"),                                              # TOML's own error
    ("seeds = 3\n", "line 2: seeds: unknown key"),
    ('[draw]\nm = { dist = "gauss", mean = 1 }\n', "line 3: draw.m.dist: dist = 'gauss'"),
    ('[draw]\nm = { dist = "uniform", low = -0.1, high = 0.5 }\n',
     "line 3: draw.m.low: uniform reaches -0.1: m = -0.1 violates m > 0"),
    ('\n[draw.alpha]\ndist = "uniform"\nlow = 0.5\nhigh = 1.0\n',
     "line 6: draw.alpha.high: uniform reaches 1: alpha = 1.0 violates alpha < 1"),
    ('[draw]\nm = { dist = "normal", mean = 0.4, std = 0.1 }\n',
     "line 3: draw.m: a normal reaches any value, but 0 < m: truncate it with low and high"),
    ('[draw]\nflip_braking = { dist = "choice", values = [0.5, 1.5] }\n',
     "draw.flip_braking.values: choice reaches 1.5: flip_braking = 1.5 violates "
     "flip_braking <= 1"),
    ('[draw]\ncontroller_variant = { dist = "uniform", low = 0, high = 1 }\n',
     "draw.controller_variant: controller_variant is an integer"),
    ('[draw]\nmm = { dist = "uniform", low = 1, high = 2 }\n',
     "line 3: draw.mm: unknown value 'mm'"),
    ('[draw]\nomega = { dist = "uniform_so3" }\n', "uniform_so3 draws the attitude"),
    ('[draw]\nomega = { dist = "uniform", low = [0, 0], high = 1 }\n',
     "draw.omega.low: needs 3 values, got 2"),
    ('[draw]\nsigma = { dist = "uniform_so3" }\n[[fixed]]\nomega = [0, 0, 0]\n',
     "line 5: fixed[0].omega: omega is not drawn"),
    ('[set]\nK_r = 3\n[[variants]]\nK_r = 4\n', "line 5: variants[0].K_r: K_r is also set"),
    ('[set]\nK_r = -3\n', "line 3: set.K_r: K_r = -3.0 violates K_r > 0"),
    ('[draw]\ndisturbance.freq = { dist = "uniform", low = 0, high = 1 }\n',
     "draw.disturbance.freq: the disturbance 'none' of scenario 'hover-upside-down' takes "
     "no arguments"),
    ("n = 0\n", "line 2: n: n = 0 violates n > 0"),
]


@pytest.mark.parametrize("text, message", BAD)
def test_a_malformed_spec_is_named_by_line_and_key(text, message):
    with pytest.raises(spec.SpecError) as e:
        _parse(HOVER + text)
    assert str(e.value).startswith("t.toml") and message in str(e.value)


def test_unknown_campaign_and_unknown_scenario():
    with pytest.raises(spec.SpecError, match="unknown campaign 'so33'; known: .*so3.*did you "
                                             "mean so3"):
        spec.load("so33")
    with pytest.raises(spec.SpecError, match="line 1: scenario: unknown scenario 'nope'"):
        _parse('scenario = "nope"\n')


def test_command_line_overrides():
    s = spec.load("so3")
    fixed = spec.with_overrides(s, sets=spec.parse_set(["omega=0,0,1", "K_r=6"]))
    assert [d.target.key for d in fixed.draws] == ["sigma"]   # omega no longer drawn
    f = fixed.flight(0)
    assert [f.scenario.start[f"omega_{i}"] for i in "123"] == [0.0, 0.0, 1.0]
    assert f.scenario.params["K_r"] == 6.0 and f.label == "inverted about x, at rest"
    for bad, msg in ((["K_r=-1"], "--set K_r = -1.0 violates K_r > 0"),
                     (["sigma_1=1"], "drawn as part of sigma"),
                     (["omega=1,2"], "needs 3 values"),
                     (["nope=1"], "unknown value 'nope'"),
                     (["K_r"], "--set takes NAME=VALUE")):
        with pytest.raises(spec.SpecError, match=bad and msg):
            spec.with_overrides(s, sets=spec.parse_set(bad))
    with pytest.raises(spec.SpecError, match="--n = 0 violates n >= 1"):
        spec.with_overrides(s, n=0)
    with pytest.raises(spec.SpecError, match="--rate = -5 violates rate > 0"):
        spec.with_overrides(s, rate=-5.0)
    half = spec.with_overrides(s, rate=500.0, duration=2.0).flight(9).scenario
    assert (half.rate, half.duration) == (500.0, 2.0)
    # the identity ignores n, not the seed or a set value
    assert spec.with_overrides(s, n=7).identity() == s.identity()
    assert spec.with_overrides(s, seed=3).identity() != s.identity()
    assert fixed.identity() != s.identity()


# --------------------------------------------------------------- outcome
def test_the_cosine_of_the_tilt_against_scipy():
    # the per-row threshold of upright_time: R_33 of the MRP in closed form, either set
    rng = np.random.default_rng(4)
    s = Rotation.random(500, random_state=rng).as_mrp() * rng.uniform(0.2, 1.8, (500, 1))
    z = Rotation.from_mrp(s).apply([0, 0, 1])
    np.testing.assert_allclose(outcome._cos_tilt(*s.T), z[:, 2], atol=1e-12)
    shadow = -s / np.sum(s * s, axis=1, keepdims=True)   # the other MRP of each attitude
    np.testing.assert_allclose(outcome._cos_tilt(*shadow.T), z[:, 2], atol=1e-12)


@pytest.mark.parametrize("k, n", [(0, 10), (3, 10), (10, 10), (9990, 10000), (1, 1)])
def test_wilson_interval_solves_its_defining_equation(k, n):
    # the interval's ends are the roots p of (k/n - p)^2 = z^2 p (1 - p) / n
    z = campaign_report.Z95
    lo, hi = campaign_report.wilson(k, n)
    f = lambda p: (k / n - p) ** 2 - z * z * p * (1 - p) / n  # noqa: E731
    phat, eps = k / n, 1e-13   # (k = 0 or n: phat itself is a root, the other one is wanted)
    want_lo = 0.0 if k == 0 else optimize.brentq(f, 0.0, phat - eps * (k == n), xtol=1e-15)
    want_hi = 1.0 if k == n else optimize.brentq(f, phat + eps * (k == 0), 1.0, xtol=1e-15)
    assert lo == pytest.approx(want_lo, abs=1e-12) and hi == pytest.approx(want_hi, abs=1e-12)
    assert math.isnan(campaign_report.wilson(0, 0)[0])


def test_outcome_of_real_flights():
    s = spec.with_overrides(spec.load("so3"), duration=3.0,
                            sets={"controller_variant": [1.0]})
    level = campaign.fly_one(s, 3, 60.0)        # level at rest: nothing to do
    assert level["success"] and level["failure"] == "" and level["reason"] == ""
    assert level["height_lost"] == pytest.approx(0.0, abs=1e-9) and level["upright_time"] == 0
    assert level["settling_time"] == 0 and level["tilt0_deg"] == 0 and level["spin0"] == 0
    assert level["recovery_end"] == 0.0 and not level["nan"]
    flip = campaign.fly_one(s, 4, 60.0)          # the paper's start, the variant's flip
    assert flip["success"] and 0.3 < flip["height_lost"] < 0.4
    assert flip["tilt0_deg"] == pytest.approx(180.0) and \
        flip["spin0"] == pytest.approx(2 * math.pi)
    assert 0 < flip["recovery_end"] < flip["upright_time"] + 0.1
    # the same start by the paper's law (Section VI) after 1 s: still recovering or tilted
    paper = campaign.fly_one(spec.with_overrides(s, duration=1.0,
                                                 sets={"controller_variant": [0.0]}), 4, 60.0)
    assert not paper["success"] and paper["failure"] in ("not upright", "recovery",
                                                         "off the reference")
    assert paper["reason"]
    # the row has every column of results.parquet
    from mrpquad.sim.store import columns
    assert set(level) == {n for n, _ in columns(s)}


def test_a_flight_past_its_time_limit_is_recorded_as_timeout():
    s = spec.with_overrides(spec.load("so3"), duration=5.0)
    r = campaign.fly_one(s, 0, 1e-9)   # stopped after the first block of steps
    assert not r["success"] and r["failure"] == "timeout"
    assert "passed its time limit at t = " in r["reason"] and r["tilt0_deg"] == 180.0


def test_a_stopped_flight_is_a_failure_with_its_reason():
    # a reference 2 km away: the flight diverges at once
    s = _parse(HOVER + f"duration = 1.0\n[set]\n\"reference.z\" = "
                       f"{10 + 1.5 * flight.DIVERGENCE_DISTANCE}\n")
    r = campaign.fly_one(s, 0, 60.0)
    assert not r["success"] and r["failure"] == "diverged"
    assert "flight diverged at t = " in r["reason"]


def test_the_disturbance_campaign_flies_the_wind_it_drew():
    from mrpquad.sim import disturbances
    s = spec.with_overrides(spec.load("disturbance"), duration=2.0)
    f = s.flight(11)
    force = [f.columns[f"disturbance.force_{i}"] for i in "123"]
    w = f.columns["disturbance.frequency"]
    assert 0.05 <= w <= 1.0 and np.linalg.norm(force) <= 5 * np.linalg.norm(
        disturbances.PAPER_FORCE) + 1e-12
    log = flight.fly(f.scenario, with_estimator=False)
    t = log.column("t")
    for i, name in enumerate(("d_x", "d_y", "d_z")):
        np.testing.assert_array_equal(log.column(name), force[i] * np.sin(w * t))
    np.testing.assert_array_equal(log.column("tau_d_2"),
                                  disturbances.PAPER_TORQUE[1] * np.sin(w * t))
    assert f.scenario.reference == "figure8" and f.scenario.start["sigma_2"] == 1.0


def test_workers_with_different_builds_are_refused(capsys):
    here = {"mrpquad": "0.2.0", "git_commit": "abc"}
    with pytest.raises(campaign.CampaignError, match="different builds of the Quadrotor FMU"):
        campaign._check_builds(["{g1}", "{g2}"], [here], here, None)
    campaign._check_builds(["{g1}"], [here], here, None)
    assert capsys.readouterr().err == ""
    campaign._check_builds(["{g1}"], [{"mrpquad": "0.1.0", "git_commit": None}], here, None)
    assert "the workers run mrpquad 0.1.0" in capsys.readouterr().err
