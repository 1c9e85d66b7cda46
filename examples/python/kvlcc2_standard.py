#!/usr/bin/env python3
"""The KVLCC2 standard manoeuvres from Python: 35 deg turns both ways, 10/10 and 20/20 zig-zags
starting each way, their indices and the IMO verdicts, and the figures as PNG files.

Notebook-style (the ``# %%`` cells run one by one in VS Code, Spyder or Jupyter); as a script:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/kvlcc2_standard.py [FOLDER]

FOLDER defaults to ./mmgkit-python-output. The numbers equal ``mmgkit standard kvlcc2``'s.
"""

# %% Set-up
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402

import mmgkit  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("output", nargs="?", default="mmgkit-python-output",
                    help="folder for the figures (default ./mmgkit-python-output)")
parser.add_argument("--ship", default="kvlcc2", help="ship file or bundled ship name")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)

ship = mmgkit.load_ship(args.ship)
L = ship.particulars["L_pp"]
print("%s: L_pp %.1f m, approach %.2f m/s (%.1f kn)"
      % (ship.name, L, ship.approach_speed, ship.approach_speed * 3600 / 1852))

# %% The runs (the standard set of `mmgkit standard`: turns with pull-out)
turns = {side: mmgkit.turning(ship, rudder_deg=35, side=side, pull_out=True)
         for side in ("starboard", "port")}
zigzags = {(angle, first): mmgkit.zigzag(ship, rudder_deg=angle, first=first)
           for angle in (10, 20) for first in ("starboard", "port")}


# %% The indices table
def verdict(indices):
    """The IMO criteria of a run: pass / fail / n.a. per criterion."""
    return ", ".join("%s %s" % (name, c["status"]) for name, c in indices["imo"].items())


print("\n%-34s %12s %12s %12s" % ("run", "advance [L]", "transfer [L]", "tact.dia [L]"))
for side, r in turns.items():
    i = r.indices
    print("%-34s %12.3f %12.3f %12.3f" % (i["title"], i["advance_L"], i["transfer_L"],
                                          i["tactical_diameter_L"]))
    print("    IMO: " + verdict(i))
print("\n%-34s %19s %19s" % ("run", "1st overshoot [deg]", "2nd overshoot [deg]"))
for key, r in zigzags.items():
    i = r.indices
    o = i["overshoots_deg"]
    print("%-34s %19.2f %19.2f" % (i["title"], o[0], o[1]))
    print("    IMO: " + verdict(i))

# %% Figure 1: the turning circles, east to the right, north up, in ship lengths
fig, ax = plt.subplots(figsize=(6, 6))
for side, r in turns.items():
    h = r.history
    ax.plot(h["y_m"] / L, h["x_m"] / L, label="35 deg to " + side + ", then pull-out")
ax.set_xlabel("east y / L")
ax.set_ylabel("north x / L")
ax.set_aspect("equal")
ax.grid(True)
ax.legend()
ax.set_title(ship.name + ": turning circles")
fig.savefig(os.path.join(args.output, "turning.png"), dpi=120, bbox_inches="tight")
plt.close(fig)

# %% Figures 2 and 3: the zig-zags, heading and rudder against time
for angle in (10, 20):
    fig, ax = plt.subplots(figsize=(8, 4))
    for first in ("starboard", "port"):
        h = zigzags[(angle, first)].history
        line, = ax.plot(h["t_s"], h["psi_deg"], label="heading, %s first" % first)
        ax.plot(h["t_s"], h["delta_deg"], "--", color=line.get_color(),
                label="rudder, %s first" % first)
    for c in (angle, -angle):
        ax.axhline(c, color="grey", linewidth=0.5)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("[deg]")
    ax.grid(True)
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1))
    ax.set_title("%s: %d/%d zig-zags" % (ship.name, angle, angle))
    fig.savefig(os.path.join(args.output, "zigzag_%d.png" % angle), dpi=120,
                bbox_inches="tight")
    plt.close(fig)

print("\nwrote turning.png, zigzag_10.png and zigzag_20.png in " + args.output)
