"""Figures of eigen result files: damping ratio against speed and the root
locus of each vehicle (oscillatory modes up to 30 Hz), and the bisection of the
linear critical speed."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_common import text  # noqa: E402

MAX_FREQUENCY = 30.0  # [Hz]: the modes a dynamics engineer reads off these figures


def speed_groups(vehicle):
    if "speeds" not in vehicle:
        return []
    return [vehicle["speeds"][k] for k in sorted(vehicle["speeds"].keys())]


def modes_by_track(groups):
    """{label: (speeds [km/h], damping ratios [-], real parts, imaginary parts)} over the speed list, each
    mode followed by its shape (the `track` dataset: eigenvector correlation), labelled by its name at the
    first speed it appears; files without `track` fall back to the mode names."""
    tracks = {}
    for g in groups:
        v = float(g.attrs["speed"]) * 3.6
        names = [text(n) for n in g["mode"][()]]
        ids = g["track"][()] if "track" in g else [None] * len(names)
        for name, tid, zeta, re, im, f in zip(names, ids, g["damping_ratio"][()], g["real_part"][()],
                                              g["imag_part"][()], g["frequency"][()]):
            if f <= 0.0 or f > MAX_FREQUENCY:
                continue
            key = name if tid is None else int(tid)
            label, entry = tracks.setdefault(key, (name, ([], [], [], [])))
            for lst, val in zip(entry, (v, zeta, re, im)):
                lst.append(val)
    out = {}
    for key, (label, entry) in tracks.items():
        while label in out:
            label += "'"
        out[label] = entry
    return out


def plot_vehicle(name, vehicle, linearization, out_dir, written):
    groups = speed_groups(vehicle)
    critical = vehicle["critical_speed"] if "critical_speed" in vehicle else None
    if groups:
        modes = modes_by_track(groups)
        fig, axes = plt.subplots(1, 2, figsize=(12, 5.5))
        for i, (mode, (v, zeta, re, im)) in enumerate(sorted(modes.items())):
            color = f"C{i % 10}"
            axes[0].plot(v, np.array(zeta) * 100, "o-", color=color, ms=3, label=mode)
            axes[1].plot(re, np.array(im) / (2 * np.pi), "o-", color=color, ms=3)
        axes[0].axhline(0.0, color="k", lw=0.8)
        axes[0].set_xlabel("speed [km/h]")
        axes[0].set_ylabel("damping ratio ζ [%]")
        axes[0].set_title("damping ratio vs speed (each mode followed by its shape)")
        axes[0].legend(fontsize=6, ncol=2)
        axes[1].axvline(0.0, color="k", lw=0.8)
        axes[1].set_xlabel("Re λ [1/s]")
        axes[1].set_ylabel("Im λ / 2π [Hz]")
        axes[1].set_title("root locus over the speed list")
        if critical is not None and text(critical.attrs["found"]) == "true":
            vc = float(critical.attrs["speed"]) * 3.6
            axes[0].axvline(vc, color="r", ls="--", lw=1, label=f"V_c {vc:.1f} km/h")
            axes[1].plot([0.0], [float(critical.attrs["hunting_frequency"])], "r*", ms=12, label="hunting at V_c")
            axes[1].legend(fontsize=8)
        fig.suptitle(f"{name}: {linearization}", fontsize=9)
        fig.tight_layout()
        path = os.path.join(out_dir, f"{name}_damping_and_root_locus.png")
        fig.savefig(path, dpi=150)
        plt.close(fig)
        written.append(path)
    if critical is not None and len(critical["history/speed"]) > 0:
        v = critical["history/speed"][()] * 3.6
        order = np.argsort(v)
        fig, ax = plt.subplots(figsize=(8, 4.5))
        ax.plot(v[order], critical["history/max_real"][()][order], "o-", color="C0")
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("speed [km/h]")
        ax.set_ylabel("largest Re λ [1/s] (structural zeros excluded)")
        if text(critical.attrs["found"]) == "true":
            vc = float(critical.attrs["speed"]) * 3.6
            ax.axvline(vc, color="r", ls="--", lw=1)
            ax.set_title(f"{name}: linear critical speed {vc:.1f} km/h, hunting "
                         f"{float(critical.attrs['hunting_frequency']):.2f} Hz ({text(critical.attrs['hunting_mode'])})")
        else:
            ax.set_title(f"{name}: no crossing in the scanned range")
        fig.tight_layout()
        path = os.path.join(out_dir, f"{name}_critical_speed.png")
        fig.savefig(path, dpi=150)
        plt.close(fig)
        written.append(path)


def plot_eigen(f, out_dir):
    written = []
    linearization = text(f.attrs.get("yaw_damper_linearization", ""))
    for name in f["vehicles"].keys():
        plot_vehicle(name, f["vehicles"][name], linearization, out_dir, written)
    return written
