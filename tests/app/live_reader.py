"""Follows a running `mdem run` the way docs/output.md ("Looking at a running run") tells users to.

live_reader.py RUN.h5.partial TIMEOUT_SECONDS MORE_FRAMES

Opens the partial file with h5py in SWMR mode as soon as the run lets it, reads /series/time,
/series/platen_force and /frames/time, then tries an ordinary open (without swmr=True) and keeps
its error message (in another process, up to three times), then refreshes until /frames/time has MORE_FRAMES more rows (and the series
more rows too) and reads them again. Prints
    rows <first> <second>
    frames <first> <second>
    plain_open <the message of the ordinary open>
    series_time <value> ...          (the second read, repr: exact round trip)
    platen_force <value> ...
    position0 <value> ...            (frame 0 of /frames/position, flattened)
Exit 0 when both reads happened and every value read is finite, 1 otherwise (saying why on
stderr), 77 when h5py is not importable.
"""
import math
import subprocess
import sys
import time

try:
    import h5py
except ImportError:
    sys.exit(77)

path, timeout, more_frames = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
deadline = time.monotonic() + timeout


def fail(why):
    print(why, file=sys.stderr)
    sys.exit(1)


# The file exists from the run's start, but until its first frame the writer holds HDF5's lock
# (it is still adding datasets); then it is in SWMR mode and opens.
f = None
while f is None:
    try:
        f = h5py.File(path, "r", libver="latest", swmr=True)
    except OSError as e:  # missing, locked
        if time.monotonic() > deadline:
            fail(f"cannot open {path} in SWMR mode: {e}")
        time.sleep(0.01)

time_ds, force_ds, frames_ds = f["/series/time"], f["/series/platen_force"], f["/frames/time"]


def refreshed_rows():
    """Rows of the series that both datasets show (a flush may be under way between the two)."""
    for d in (time_ds, force_ds, frames_ds):
        d.refresh()
    return min(time_ds.shape[0], force_ds.shape[0])


first = refreshed_rows()
while first == 0:  # live, but nothing flushed yet
    if time.monotonic() > deadline:
        fail("the partial file never showed a series row")
    time.sleep(0.01)
    first = refreshed_rows()
first_frames = frames_ds.shape[0]
values = list(time_ds[:first]) + list(force_ds[:first])

# Refused while the run writes; it opens only in the moment a checkpoint has the file closed. In
# another process: within this one HDF5 would share the file already open in SWMR mode.
plain = "opened"
for attempt in range(3):
    opener = "import sys, h5py\ntry:\n    h5py.File(sys.argv[1], 'r').close()\nexcept OSError as e:\n    print(e)"
    said = subprocess.run([sys.executable, "-c", opener, path], capture_output=True, text=True).stdout.strip()
    if said:
        plain = said
        break

second = refreshed_rows()
while second <= first or frames_ds.shape[0] < first_frames + more_frames:
    if time.monotonic() > deadline:
        fail(f"/series/time went from {first} to {second} rows, /frames/time from {first_frames} to "
             f"{frames_ds.shape[0]} (waited for {more_frames} more)")
    time.sleep(0.01)
    second = refreshed_rows()
series_time = list(time_ds[:second])
platen_force = list(force_ds[:second])
second_frames = frames_ds.shape[0]
position0 = list(f["/frames/position"][0].ravel())
values += series_time + platen_force + position0
if not all(math.isfinite(v) for v in values):
    fail("a value read is not finite")

print("rows", first, second)
print("frames", first_frames, second_frames)
print("plain_open", plain)
print("series_time", *(repr(float(v)) for v in series_time))
print("platen_force", *(repr(float(v)) for v in platen_force))
print("position0", *(repr(float(v)) for v in position0))
