"""Tandem-cam identification (MODEL.md section 5): synthetic recovery, averaging, shipped data."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from runflat import identification as ident
from runflat.contact import fit_half_length, half_length
from runflat.enveloping import CamParameters
from runflat.io import read_cleat, read_footprint

DATA = Path(__file__).resolve().parents[1] / "data"
BOUNDS = {"p_ls": [0.1, 2.0], "p_ae": [0.3, 6.0], "p_be": [0.3, 6.0], "p_ce": [1.0, 6.0]}
INITIAL = {"p_ls": 0.6, "p_ae": 1.6, "p_be": 1.4, "p_ce": 1.7}
QA1, QA2 = -1.305e-5, 0.0021          # MP, Table 3.3
R0 = 0.318
X = np.round(np.arange(-0.300, 0.2005, 0.001), 3)
LOADS, HEIGHTS = (2000.0, 4000.0, 6000.0), (10.0, 20.0, 30.0)

# Table 3.4 (MODEL.md section 3) and Table 3.2 radii
PUBLISHED = {
    "GE": (0.6131, 1.9073, 1.0845, 1.3909, 0.317),
    "BT": (0.5057, 1.4403, 1.7568, 2.0774, 0.319),
    "DS": (0.5696, 1.3396, 1.6708, 2.1101, 0.314),
    "MP": (0.5470, 1.9397, 1.1174, 1.4176, 0.318),
}


def synthetic(truths, noise=(0.0, 0.0), seed=0):
    """Cleat records of the model itself (one truth per test or one for all), optional white noise."""
    rng = np.random.default_rng(seed)
    parts = []
    conds = [(F, h) for F in LOADS for h in HEIGHTS]
    if isinstance(truths, CamParameters):
        truths = [truths] * len(conds)
    for (F, h), p in zip(conds, truths):
        w, fax = ident.cleat_response(p, R0, X, h * 1e-3, F, half_length(F, QA1, QA2))
        parts.append(pd.DataFrame({
            "load_N": F, "cleat_height_mm": h, "X_m": X,
            "w_m": w + rng.normal(0, noise[0], X.size) if noise[0] else w,
            "Fax_N": fax + rng.normal(0, noise[1], X.size) if noise[1] else fax,
        }))
    return pd.concat(parts, ignore_index=True)


TRUE = CamParameters(0.547, 1.9397, 1.1174, 1.4176)


# --------------------------------------------------------------------------- #
# pieces
# --------------------------------------------------------------------------- #
def test_noise_sigma_recovers_white_noise_on_a_step_response():
    rng = np.random.default_rng(3)
    t = ident.cleat_tests(synthetic(TRUE), QA1, QA2)[4]
    for sig, y in ((8e-5, t.w_m), (12.0, t.Fax_N)):
        est = [ident.noise_sigma(y + rng.normal(0, sig, y.size)) for _ in range(20)]
        assert np.mean(est) == pytest.approx(sig, rel=0.05)
    # the noise-free step response itself reads as (almost) no noise
    assert ident.noise_sigma(t.w_m) < 1e-3 * 0.02
    assert ident.noise_sigma(t.w_m, floor=1e-5) == 1e-5


def test_cleat_tests_split_sort_and_scales():
    df = synthetic(TRUE).sample(frac=1.0, random_state=1).sort_values(["X_m"], kind="stable")
    df = df.sort_values(["load_N", "cleat_height_mm", "X_m"], ascending=[False, False, True])
    tests = ident.cleat_tests(df, QA1, QA2)
    assert [(t.load_N, t.cleat_height_mm) for t in tests] == [(F, h) for F in LOADS for h in HEIGHTS]
    t = tests[0]
    assert t.half_length_m == pytest.approx(QA1 * 2000 + QA2 * np.sqrt(2000))
    # noise-free: the scales fall back to their floors
    assert t.sigma_w_m == pytest.approx(1e-3 * 0.010)
    assert t.sigma_Fax_N == pytest.approx(1e-3 * 2000 * 0.010 / (2 * t.half_length_m))
    fixed = ident.cleat_tests(df, QA1, QA2, sigma=(1e-4, 10.0))
    assert (fixed[3].sigma_w_m, fixed[3].sigma_Fax_N) == (1e-4, 10.0)
    with pytest.raises(ValueError, match="half contact length"):
        ident.cleat_tests(df, -1.0, 0.0)


def test_ridge_coordinates_round_trip():
    q = ident.to_ridge(TRUE)
    assert q["ln_kappa"] == pytest.approx(np.log(TRUE.p_be / (TRUE.p_ce * TRUE.p_ae**TRUE.p_ce)))
    assert q["inv_p_be"] == pytest.approx(1 / TRUE.p_be)
    back = ident.from_ridge(q["p_ls"], q["p_ce"], q["ln_kappa"], q["inv_p_be"])
    for k in ident.PARAMETERS:
        assert getattr(back, k) == pytest.approx(getattr(TRUE, k), rel=1e-13)


def test_ridge_position_maps_the_bound_box():
    q = ident.to_ridge(TRUE)
    s = ident._ridge_position(q["p_ce"], q["ln_kappa"], q["inv_p_be"], BOUNDS)
    assert 0 < s < 1
    p = ident._from_position(TRUE.p_ls, TRUE.p_ce, q["ln_kappa"], s, BOUNDS)
    assert p.p_ae == pytest.approx(TRUE.p_ae, rel=1e-12) and p.p_be == pytest.approx(TRUE.p_be, rel=1e-12)
    big = ident._from_position(TRUE.p_ls, TRUE.p_ce, q["ln_kappa"], 0.0, BOUNDS)
    small = ident._from_position(TRUE.p_ls, TRUE.p_ce, q["ln_kappa"], 1.0, BOUNDS)
    # the ends of the ridge are where p_ae or p_be reaches a bound; kappa is kept
    assert max(big.p_ae / 6.0, big.p_be / 6.0) == pytest.approx(1.0)
    assert min(small.p_ae / 0.3, small.p_be / 0.3) == pytest.approx(1.0)
    for p in (big, small):
        assert p.kappa == pytest.approx(TRUE.kappa, rel=1e-12)
        assert 0.3 - 1e-12 <= p.p_ae <= 6 + 1e-12 and 0.3 - 1e-12 <= p.p_be <= 6 + 1e-12


def test_random_effects_mean_limits_and_hand_example():
    x = np.array([1.0, 2.0, 4.0])
    # equal errors: the plain mean, whatever the heterogeneity
    assert ident.random_effects_mean(x, [0.1, 0.1, 0.1])[0] == pytest.approx(x.mean())
    # consistent estimates (Q < k - 1): tau = 0 and the inverse-variance mean
    m, se, tau = ident.random_effects_mean(x, [1.0, 2.0, 4.0])
    w = 1 / np.array([1.0, 4.0, 16.0])
    assert tau == 0.0 and m == pytest.approx(np.sum(w * x) / np.sum(w))
    assert se == pytest.approx(1 / np.sqrt(np.sum(w)))
    # hand-computed DerSimonian-Laird: se = 0.5, 0.5, 1
    m, se, tau = ident.random_effects_mean(x, [0.5, 0.5, 1.0])
    w = np.array([4.0, 4.0, 1.0])
    mf = (4 + 8 + 4) / 9
    q = np.sum(w * (x - mf) ** 2)
    tau2 = (q - 2) / (9 - 33 / 9)
    ws = 1 / (np.array([0.25, 0.25, 1.0]) + tau2)
    assert tau == pytest.approx(np.sqrt(tau2))
    assert m == pytest.approx(np.sum(ws * x) / np.sum(ws))
    # unusable errors are left out; none usable: plain mean
    assert ident.random_effects_mean([1.0, 3.0, 100.0], [1.0, 1.0, np.nan])[0] == pytest.approx(2.0)
    assert ident.random_effects_mean([1.0, 3.0], [np.nan, 0.0])[0] == pytest.approx(2.0)


def test_ridge_mean_stays_on_the_ridge_naive_mean_does_not():
    q = ident.to_ridge(TRUE)
    on_ridge = [ident.from_ridge(TRUE.p_ls, TRUE.p_ce, q["ln_kappa"], 1 / pbe)
                for pbe in (0.35, 1.1, 5.5)]
    m = ident.ridge_mean(on_ridge)
    assert m.kappa == pytest.approx(TRUE.kappa, rel=1e-12)
    assert 1 / m.p_be == pytest.approx(np.mean([1 / p.p_be for p in on_ridge]))
    naive = ident.naive_mean(on_ridge)
    assert abs(naive.kappa / TRUE.kappa - 1) > 0.1
    # and the ridge mean reproduces a ridge point's cleat test far better than the naive mean
    t = ident.cleat_tests(synthetic(on_ridge[1]), QA1, QA2)[8]
    rw_m, _ = ident.reproduction([t], R0, m)
    rw_n, _ = ident.reproduction([t], R0, naive)
    assert rw_m[0] < rw_n[0] / 3
    # weights: an uninformative set hardly moves the precision-weighted ridge coordinate
    m2 = ident.ridge_mean(on_ridge, inv_p_be_stderr=[10.0, 0.1, 10.0])
    assert 1 / m2.p_be == pytest.approx(1 / 1.1, rel=0.01)


# --------------------------------------------------------------------------- #
# fits
# --------------------------------------------------------------------------- #
@pytest.mark.parametrize("truth", [TRUE, CamParameters(0.5057, 1.4403, 1.7568, 2.0774),
                                   CamParameters(0.8, 0.9, 0.6, 3.0)])
def test_noise_free_single_tests_are_recovered_exactly(truth):
    tests = ident.cleat_tests(synthetic(truth), QA1, QA2)
    for t in (tests[0], tests[8]):          # 2000 N / 10 mm and 6000 N / 30 mm
        fit = ident.fit_test(t, R0, BOUNDS, INITIAL)
        assert fit.success and not fit.at_bound
        for k in ident.PARAMETERS:
            assert getattr(fit.params, k) == pytest.approx(getattr(truth, k), rel=1e-7)
        assert fit.rmse_w_m[0] < 1e-12 and fit.rmse_Fax_N[0] < 1e-8


def test_noise_free_joint_fit_and_identify_tyre_are_exact():
    res = ident.identify_tyre(synthetic(TRUE), "SYN", R0, QA1, QA2, BOUNDS, INITIAL)
    for method in ("mean", "joint"):
        row = res.parameters.set_index("method").loc[method]
        for k in ident.PARAMETERS:
            assert row[k] == pytest.approx(getattr(TRUE, k), rel=1e-7)
    assert res.reproduction.filter(like="rmse_w_m").drop(columns="rmse_w_m_naive_mean").max().max() < 1e-10


def test_noisy_fit_reproduces_to_the_noise_and_shows_the_ridge():
    sw, sf = 8e-5, 12.0
    tests = ident.cleat_tests(synthetic(TRUE, noise=(sw, sf), seed=11), QA1, QA2)
    for t in (tests[0], tests[5]):
        fit = ident.fit_test(t, R0, BOUNDS, INITIAL)
        assert fit.rmse_w_m[0] == pytest.approx(sw, rel=0.15)
        assert fit.rmse_Fax_N[0] == pytest.approx(sf, rel=0.15)
        assert fit.redchi == pytest.approx(1.0, abs=0.2)
        # well-determined coordinates: within 4 standard errors of the truth, and precise
        q, qt = ident.to_ridge(fit.params), ident.to_ridge(TRUE)
        for k in ("p_ls", "p_ce", "ln_kappa"):
            assert abs(q[k] - qt[k]) < 4 * fit.stderr[k]
        assert fit.stderr["p_ls"] / fit.params.p_ls < 0.01
        # p_ae and p_be trade off along the ridge: correlation near +1, large relative errors
        assert fit.corr_pae_pbe > 0.99
        assert fit.stderr["p_be"] / fit.params.p_be > 10 * fit.stderr["p_ce"] / fit.params.p_ce


def test_bound_hit_is_flagged_and_warned():
    t = ident.cleat_tests(synthetic(TRUE), QA1, QA2)[8]
    tight = {**BOUNDS, "p_ce": [1.0, 1.3]}
    fit = ident.fit_test(t, R0, tight, {**INITIAL, "p_ce": 1.2})
    assert fit.at_bound and "p_ce=upper" in fit.bounds_hit
    assert "WARNING: p_ce at its upper bound" in fit.report
    assert fit.params.p_ce == pytest.approx(1.3)


def test_non_convergence_is_an_error_naming_the_test():
    t = ident.cleat_tests(synthetic(TRUE, noise=(8e-5, 12.0)), QA1, QA2)[4]
    with pytest.raises(ident.ConvergenceError, match="load_N=4000, cleat_height_mm=20.*converge"):
        ident.fit_test(t, R0, BOUNDS, INITIAL, max_nfev=3)


def test_bad_settings_are_refused():
    t = ident.cleat_tests(synthetic(TRUE), QA1, QA2)[0]
    with pytest.raises(ValueError, match="initial p_ls"):
        ident.fit_test(t, R0, BOUNDS, {**INITIAL, "p_ls": 3.0})
    with pytest.raises(ValueError, match="lower .* must be below"):
        ident.fit_test(t, R0, {**BOUNDS, "p_be": [2.0, 1.0]}, INITIAL)
    with pytest.raises(ValueError, match="cleat height"):
        ident.fit_test(t, 0.02, BOUNDS, INITIAL)          # 10 mm step vs a 6 mm minimum cam


# --------------------------------------------------------------------------- #
# shipped data
# --------------------------------------------------------------------------- #
@pytest.fixture(scope="module")
def shipped():
    out = {}
    for tyre, pub in PUBLISHED.items():
        fp = read_footprint(DATA / "footprint" / f"{tyre}.csv")
        qa1, qa2, _ = fit_half_length(fp["Fz_N"], fp["half_length_m"])
        out[tyre] = ident.identify_tyre(read_cleat(DATA / "cleat" / f"{tyre}.csv"), tyre, pub[4],
                                        qa1, qa2, BOUNDS, INITIAL)
    return out


@pytest.mark.parametrize("tyre", list(PUBLISHED))
def test_shipped_data_mean_matches_table_3_4(shipped, tyre):
    mean = shipped[tyre].parameters.set_index("method").loc["mean"]
    p_ls, p_ce = PUBLISHED[tyre][0], PUBLISHED[tyre][3]
    assert mean["p_ls"] == pytest.approx(p_ls, rel=0.05)
    assert mean["p_ce"] == pytest.approx(p_ce, rel=0.05)


@pytest.mark.parametrize("tyre", list(PUBLISHED))
def test_shipped_data_every_single_test_reproduced(shipped, tyre):
    c = shipped[tyre].conditions
    assert len(c) == 9 and c["success"].all()
    assert c["rmse_w_m"].max() <= 0.2e-3
    assert c["rmse_Fax_N"].max() <= 30.0


def test_output_tables_layout(shipped):
    res = shipped["MP"]
    assert list(res.conditions.columns) == ident.CONDITION_COLUMNS
    assert list(res.parameters.columns) == ident.PARAMETER_COLUMNS
    assert list(res.parameters["method"]) == ["mean", "joint"]
    assert list(res.reproduction.columns) == ident.REPRODUCTION_COLUMNS
    for df in (res.conditions, res.reproduction):
        keys = list(zip(df["load_N"], df["cleat_height_mm"]))
        assert keys == sorted(keys) and len(set(keys)) == 9
    assert res.conditions["at_bound"].dtype == bool
    assert (res.conditions["at_bound"] == (res.conditions["bounds_hit"] != "")).all()
    # the per-test column of the reproduction table is the per-test fit itself
    np.testing.assert_allclose(res.reproduction["rmse_w_m_per_test"], res.conditions["rmse_w_m"])
    # the mean set keeps the geometric mean of the per-test lower-edge coefficients
    assert res.parameters.loc[0, "kappa"] == pytest.approx(
        np.exp(np.log(res.conditions["kappa"]).mean()), rel=1e-10)
    assert res.report.count("[[Fit]]") == 10 and res.report.count("[[Variables]]") == 10
