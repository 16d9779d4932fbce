"""Loads run.xdmf with ParaView's XDMF readers, as ParaView's File > Open offers them, and prints
what each reader makes of every time step, one line per grid:

    READER TIME GRID POINTS CELLS XMIN XMAX

TIME with all 17 digits, GRID the grid's index in the file (0 discs, 1 pore-springs), XMIN and
XMAX the grid's bounds along x (so a reader that shows the wrong frame's positions is seen). Used by
tests/solver/test_xdmf_paraview.cpp, which compares the lines with run.h5. Run with pvpython
(Debian's python3-paraview); exits with 77 when ParaView's Python modules cannot be imported.

    pvpython tests/solver/xdmf_frames.py /abs/path/run.xdmf [Xdmf3ReaderS Xdmf3ReaderT XDMFReader]
"""
import sys

try:
    from paraview import simple, servermanager
except ImportError as e:  # no ParaView: the test skips, saying so
    print("paraview.simple is not importable: %s" % e, file=sys.stderr)
    sys.exit(77)


def leaves(data):
    """The datasets of a composite output, in order."""
    out = []
    it = data.NewIterator()
    it.SkipEmptyNodesOff()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        out.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return out


def main():
    path = sys.argv[1]
    readers = sys.argv[2:] or ["Xdmf3ReaderS", "Xdmf3ReaderT", "XDMFReader"]
    for name in readers:
        # The legacy reader takes a list of files, the XDMF3 ones a file.
        files = {"FileNames": [path]} if name == "XDMFReader" else {"FileName": path}
        reader = getattr(simple, name)(**files)
        times = list(reader.TimestepValues) if reader.TimestepValues else []
        print("%s steps %d" % (name, len(times)), flush=True)
        for t in times:
            reader.UpdatePipeline(t)
            for k, ds in enumerate(leaves(servermanager.Fetch(reader))):
                if ds is None:
                    print("%s %.17g %d -1 -1 0 0" % (name, t, k), flush=True)
                    continue
                b = ds.GetBounds()
                print("%s %.17g %d %d %d %.17g %.17g" % (name, t, k, ds.GetNumberOfPoints(),
                                                      ds.GetNumberOfCells(), b[0], b[1]), flush=True)
        simple.Delete(reader)


main()
