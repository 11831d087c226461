"""Stage "run": one slug impact in one code. scene.py places the slug above the two-half
target; runners.py launches YADE, LIGGGHTS or LAMMPS on it and returns the same record from
each; impulse.py integrates the transmitted momenta; watch.py judges the run (energy, overlap,
momentum balance); impact.py is the case: validate, prepare once, run, judge, summarise."""
