"""Fixtures for the TMP-interface tests: the shared scenes, each opened in a real interface."""

from __future__ import annotations

import pytest

from interface_scenes import FREE, RINGED

from tmp_idan_cli.tmp_interface.interface import TmpInterface


@pytest.fixture
def free_scene():  # type: ignore[no-untyped-def]
    with TmpInterface(FREE) as tmpi:
        yield tmpi


@pytest.fixture
def ringed_scene():  # type: ignore[no-untyped-def]
    with TmpInterface(RINGED) as tmpi:
        yield tmpi
