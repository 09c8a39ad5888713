"""Figures of the results stage: body-acceleration PSDs, total stiffness, W_k (MODEL.md section 7)."""

from __future__ import annotations

import numpy as np

from runflat.plots import save, style

__all__ = ["psd_page", "total_stiffness", "wk_weighting"]

_LOCATIONS = (("front_axle", "front axle", "C0"), ("rear_axle", "rear axle", "C1"),
              ("cog", "c.o.g.", "k"))


def _fmt(v):
    v = float(v)
    return str(int(v)) if v.is_integer() else f"{v:g}"


def psd_page(psd, conditions, band_Hz, title, path):
    """One page of body-acceleration PSDs: a panel per (road, speed), log--log.

    Parameters
    ----------
    psd : pandas.DataFrame
        PSD rows of one tyre and one sprung mass: ``road, speed_kmh, location,
        f_Hz, psd_m2s4_per_Hz`` (locations ``cog``, ``front_axle``, ``rear_axle``).
    conditions : sequence of (str, float)
        (road, speed [km/h]) in panel order; each road is one row of panels.
    band_Hz : (float, float)
        Frequency axis [Hz].
    title : str
        Page title.
    path : str or Path
        Output image.

    Raises
    ------
    ValueError
        If a condition has no PSD rows.
    """
    plt = style()
    roads = list(dict.fromkeys(r for r, _ in conditions))
    ncol = max(sum(1 for r, _ in conditions if r == road) for road in roads)
    fig, axes = plt.subplots(len(roads), ncol, figsize=(4.0 * ncol, 2.6 * len(roads)),
                             squeeze=False, sharex=True)
    lo, hi = float(band_Hz[0]), float(band_Hz[1])
    groups = {k: g for k, g in psd.groupby(["road", "speed_kmh", "location"], sort=False)}
    used = set()
    for road_i, road in enumerate(roads):
        speeds = [v for r, v in conditions if r == road]
        for j in range(ncol):
            ax = axes[road_i, j]
            if j >= len(speeds):
                ax.set_visible(False)
                continue
            speed = float(speeds[j])
            ymin, ymax = np.inf, 0.0
            for loc, label, color in _LOCATIONS:
                g = groups.get((road, speed, loc))
                if g is None:
                    raise ValueError(f"no PSD of location '{loc}' for road {road} at "
                                     f"{speed:g} km/h ({title})")
                f = g["f_Hz"].to_numpy(dtype=float)
                s = g["psd_m2s4_per_Hz"].to_numpy(dtype=float)
                keep = (f >= lo) & (f <= hi) & (s > 0)
                ax.loglog(f[keep], s[keep], color=color, label=label,
                          lw=1.4 if loc == "cog" else 1.0)
                if keep.any():
                    ymin, ymax = min(ymin, s[keep].min()), max(ymax, s[keep].max())
            used.add((road_i, j))
            ax.set_xlim(lo, hi)
            if ymax > 0:
                ax.set_ylim(max(ymin, ymax * 1e-6) / 2, ymax * 2)
            ax.set_title(f"road {road}, {_fmt(speed)} km/h", fontsize=9)
            if j == 0:
                ax.set_ylabel("PSD [(m/s²)²/Hz]")
            if road_i == len(roads) - 1:
                ax.set_xlabel("frequency [Hz]")
    axes[0, 0].legend(loc="lower left", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, path)


def total_stiffness(table, run_flat, path):
    """Total stiffness of suspension and tyre and the run-flat/conventional difference.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`runflat.tables.total_stiffness_table`: ``axle, load_N``, one
        column per tyre [N/m], ``conventional_mean``, ``run_flat_mean`` [N/m],
        ``difference_pct`` [%].
    run_flat : mapping of str to bool
        Run-flat flag per tyre code (the tyre columns plotted, in this order).
    path : str or Path
        Output image.
    """
    from runflat.tables import DIFF_PCT

    plt = style()
    axles = list(dict.fromkeys(table["axle"]))
    fig, axes = plt.subplots(2, len(axles), figsize=(4.6 * len(axles), 5.6), squeeze=False,
                             sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    tyres = [t for t in run_flat if t in table.columns]
    conv = [t for t in tyres if not run_flat[t]]
    rft = [t for t in tyres if run_flat[t]]
    for j, axle in enumerate(axles):
        g = table[table["axle"] == axle]
        F = g["load_N"].to_numpy(dtype=float)
        ax, axd = axes[0, j], axes[1, j]
        for i, t in enumerate(tyres):
            ax.plot(F, g[t].to_numpy(dtype=float) / 1e3, color=f"C{i}",
                    ls="-" if run_flat[t] else "--", label=f"{t}{'*' if run_flat[t] else ''}")
        ax.set_title(f"{axle} suspension + tyre")
        ax.set_ylabel("k_tot [kN/m]")
        for c in conv:
            for r in rft:
                d = (g[r].to_numpy(dtype=float) / g[c].to_numpy(dtype=float) - 1.0) * 100.0
                axd.plot(F, d, lw=0.8, alpha=0.7, label=f"{r} vs {c}")
        if conv and rft:
            axd.plot(F, g[DIFF_PCT].to_numpy(dtype=float), "k", lw=1.8,
                     label="RFT avg vs conv. avg")
        axd.axhline(0.0, color="0.5", lw=0.6)
        axd.set_xlabel("tyre load F_z [N]")
        axd.set_ylabel("difference [%]")
        if j == 0:
            ax.legend(loc="lower right", fontsize=8, title="* = run-flat", title_fontsize=8)
            axd.legend(loc="best", fontsize=7, ncol=2)
    fig.tight_layout()
    save(fig, path)


def wk_weighting(f_Hz, wk, band_Hz, path):
    """The ISO 2631-1 weighting ``W_k`` over frequency, with the comfort band.

    Parameters
    ----------
    f_Hz : array_like
        Frequencies [Hz].
    wk : array_like
        ``|W_k(f)|`` [-] (:func:`runflat.comfort.wk_weighting`).
    band_Hz : (float, float)
        Comfort-index band [Hz], shaded.
    path : str or Path
        Output image.
    """
    plt = style()
    f = np.asarray(f_Hz, dtype=float)
    w = np.asarray(wk, dtype=float)
    fig, (ax, axdb) = plt.subplots(2, 1, figsize=(5.5, 5.0), sharex=True)
    ax.loglog(f, w, "C0")
    ax.axvspan(band_Hz[0], band_Hz[1], color="C2", alpha=0.08,
               label=f"comfort band {band_Hz[0]:g}–{band_Hz[1]:g} Hz")
    ax.set_ylabel("|W_k| [-]")
    ax.set_title("ISO 2631-1:1997 frequency weighting W_k (vertical)")
    ax.legend(loc="lower center")
    axdb.semilogx(f, 20.0 * np.log10(np.maximum(w, 1e-12)), "C0")
    axdb.axvspan(band_Hz[0], band_Hz[1], color="C2", alpha=0.08)
    axdb.set_ylim(-40, 5)
    axdb.set_xlabel("frequency [Hz]")
    axdb.set_ylabel("W_k [dB]")
    save(fig, path)
