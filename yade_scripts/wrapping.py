# -*- coding: utf-8 -*-
"""What the benchmark's wrappers (tuned.py, timed.py) share: change each case's set-up after
the contact law is made, then run the scene named on the command line.

    yade -n -x yade_scripts/WRAPPER.py [its own argument] yade_scripts/SCENE.py case.table

Not imported by any scene, so a scene's key (harness/studies/sweep.SCENE_FILES) does not hold it.
"""
import os
import sys

import common


def after_contact_law(hook):
    """hook(p) runs after common.contact_law(p), i.e. after O.reset() and the engines of each
    case exist"""
    law = common.contact_law

    def contact_law(p):
        out = law(p)
        hook(p)
        return out
    common.contact_law = contact_law


def run_scene(argv, main_globals):
    """run the scene script argv[0] with the arguments argv[1:], in the wrapper's own (the
    __main__) namespace: PyRunner commands such as bond_watch.step() look there, so a
    runpy.run_path namespace would break them"""
    script = os.path.abspath(argv[0])
    sys.argv = [script] + list(argv[1:])
    main_globals["__file__"] = script
    exec(compile(open(script).read(), script, "exec"), main_globals)
