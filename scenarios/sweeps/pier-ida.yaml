# IDA of the demo pier (scenarios/rc-pier-elcentro.yaml: RC pier, 100 mm discs, a 35 t deck)
# under the three records of records/data/ (El Centro 1940, Loma Prieta 1989, Northridge 1994),
# each scaled to four PGA levels: 12 runs of 8 s (the strong shaking of all three; the
# Northridge peak at 8.14 s is just outside, its strong phase is not).
#   mdem sweep scenarios/sweeps/pier-ida.yaml -o pier-ida/ --jobs 2
#   mdem report pier-ida/
# Wall time: 884 s (14 min 44 s) on 2 quiet cores, measured (each run of 8 s, ~2.9·10⁶ steps of
# 297 discs, took 131–160 s on one thread); rerun the same command to continue an interrupted
# sweep. Docs: docs/sweep.md.
scenario: ../rc-pier-elcentro.yaml
records: {folder: ../../records/data, unit: g}   # unit: for Northridge.dat (time, accel [g]); AT2 files state theirs
intensity:
  measure: PGA
  levels: [0.1 g, 0.3 g, 0.5 g, 0.7 g]
seeds: [1]
duration: 8 s
collapse: {drift: 10 %}
checkpoint_every: 2min
