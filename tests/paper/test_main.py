"""``python -m spinup_cli.paper``: the baseline is an argument; a bad target is refused."""

import pytest

from spinup_cli.paper.__main__ import TARGETS, main


def test_without_a_baseline_it_prints_its_usage(tmp_path):
    with pytest.raises(SystemExit) as stopped:
        main(["fig6", str(tmp_path / "f.png")])
    assert "--baseline CONFIG TARGET OUT" in str(stopped.value.code)
    assert not (tmp_path / "f.png").exists()


def test_an_unknown_target_is_named_and_nothing_is_written(tmp_path):
    with pytest.raises(SystemExit) as stopped:
        main(["--baseline", "configs/baseline.toml", "fig11", str(tmp_path / "f.png")])
    assert stopped.value.code == "unknown target 'fig11'; see the module's docstring"
    assert not (tmp_path / "f.png").exists()


def test_every_target_is_documented():
    from spinup_cli.paper import __main__

    assert len(TARGETS) >= 9
    for target in TARGETS:
        assert target in __main__.__doc__, target
