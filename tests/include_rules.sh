#!/bin/sh
# A library (and app/, bench/, fuzz/) includes another library's headers only from that
# library's public list below (docs/architecture.md, "Public headers"). The include path
# still lets any file name any header; this check is what keeps private ones private.
# Tests are exempt: they may test a library's private parts. Usage: include_rules.sh <source dir>
set -eu
cd "$1"
public="
h5/file.hpp
solver/assembly.hpp solver/material.hpp solver/model.hpp solver/simulation.hpp solver/run.hpp
solver/run_writer.hpp solver/checkpoint.hpp solver/threads.hpp
records/records.hpp records/baseline.hpp records/generators.hpp records/integrate.hpp records/interpolate.hpp
records/readers.hpp records/record.hpp records/resample.hpp records/response_spectrum.hpp records/scaling.hpp
records/support_motion.hpp records/time_series.hpp records/units.hpp
structures/templates.hpp structures/packing.hpp structures/measure.hpp structures/geometry.hpp structures/rng.hpp
calibrate/calibrate.hpp calibrate/curves.hpp calibrate/elastic.hpp calibrate/journal.hpp calibrate/lab_test.hpp
reports/report.hpp reports/calibration_report.hpp reports/sweep_table.hpp reports/sweep_report.hpp
reports/run_file.hpp reports/plots.hpp
validation/section_analysis.hpp
"
# app/ is the top: only bench/ and fuzz/ use mdem_app, and they drive its readers directly.
libs="h5 solver records structures calibrate reports validation"
bad=0
for dir in $libs app bench fuzz; do
  [ -d "$dir" ] || continue
  for f in $(find "$dir" -name '*.cpp' -o -name '*.hpp'); do
    for inc in $(sed -n 's/^#include "\([a-z0-9_]*\/[a-z0-9_/]*\.hpp\)".*/\1/p' "$f"); do
      owner=${inc%%/*}
      [ "$owner" = "$dir" ] && continue
      case " $libs " in *" $owner "*) ;; *) continue ;; esac
      case " $(echo $public) " in
        *" $inc "*) ;;
        *) echo "$f includes $inc, a private header of $owner/"; bad=1 ;;
      esac
    done
  done
done
exit $bad
