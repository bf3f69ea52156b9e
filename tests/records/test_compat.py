"""mjshift.records.compat: one module knows every older record form; the old import paths still reach it."""

import subprocess
import sys


def test_the_old_import_paths_reach_the_one_implementation():
    from mjshift import physics
    from mjshift.campaign import runner
    from mjshift.evolve import loop
    from mjshift.records import campaign_file, compat

    for name in ("LEGACY_PRESETS", "ADDED_FIELDS", "REMOVED_FIELDS", "with_added_fields", "physics_from_dict"):
        assert getattr(physics, name) is getattr(compat, name)
    assert loop.same_configuration is compat.same_configuration
    assert runner._with_added_fields is compat.with_added_preset_fields
    assert runner.ADDED_PRESET_FIELDS is compat.ADDED_PRESET_FIELDS
    assert campaign_file.RECORDED_DEFAULT_ENGINE == compat.RECORDED_DEFAULT_ENGINE == "mujoco"


def test_the_physics_layer_does_not_import_the_records_layer():
    code = "import sys, mjshift.physics; print(any(m.startswith('mjshift.records') for m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_every_older_form_is_in_the_table():
    from mjshift.records import compat

    for name in ("ADDED_FIELDS", "REMOVED_FIELDS", "LEGACY_PRESETS", "ADDED_PRESET_FIELDS", "RECORDED_DEFAULT_LATTICE",
                 "RECORDED_DEFAULT_ENGINE", "OLD_COLUMNS", "checkpoint.pkl", "same_configuration"):
        assert name in compat.__doc__
