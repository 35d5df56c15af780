#!/usr/bin/python3
"""Report figures from raildyn HDF5 result files (called by `raildyn plot`).

One module per scenario kind (plot_<kind>.py beside this file), chosen by the
file's root attribute `scenario_kind`. Figures are PNG files at 150 dpi,
sized for an A4 report.
"""
import argparse
import os
import sys

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_rig  # noqa: E402
import plot_characterization  # noqa: E402
import plot_comparison  # noqa: E402
import plot_contact  # noqa: E402
import plot_track  # noqa: E402
import plot_eigen  # noqa: E402
import plot_time_domain  # noqa: E402
import plot_curving  # noqa: E402
import plot_ride  # noqa: E402
import plot_stability  # noqa: E402
import plot_hunting_comparison  # noqa: E402

# scenario kind -> function(h5py.File, output folder) -> list of written PNG paths
PLOTTERS = {
    "damper_rig": plot_rig.plot_damper_rig,
    "damper_characterization": plot_characterization.plot_damper_characterization,
    "damper_comparison": plot_comparison.plot_damper_comparison,
    "contact": plot_contact.plot_contact,
    "track": plot_track.plot_track,
    "eigen": plot_eigen.plot_eigen,
    "time_domain": plot_time_domain.plot_time_domain,
    "curving": plot_curving.plot_curving,
    "ride": plot_ride.plot_ride,
    "stability": plot_stability.plot_stability,
    "hunting_comparison": plot_hunting_comparison.plot_hunting_comparison,
    "comparison": plot_hunting_comparison.plot_hunting_comparison,  # result files of raildyn 0.1
}


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("result", help="raildyn HDF5 result file")
    parser.add_argument("-o", "--output", required=True, help="folder for the PNG files")
    args = parser.parse_args()
    with h5py.File(args.result, "r") as f:
        kind = text(f.attrs.get("scenario_kind", ""))
        if kind not in PLOTTERS:
            print(f"raildyn plot: {args.result}: no plots for scenario kind '{kind}'", file=sys.stderr)
            return 2
        os.makedirs(args.output, exist_ok=True)
        for path in PLOTTERS[kind](f, args.output):
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
