"""Sweep fatigue totals: fatigue_totals.csv from summary rows (weights normalised to 1)."""

from __future__ import annotations

import csv

import pytest

from tensim.sweep import write_fatigue_totals


def test_totals_file(tmp_path):
    rows = [
        {
            "case": "a",
            "status": "ok",
            "weight": "1",
            "fatigue_damage_per_hour_top": "2e-6",
            "fatigue_damage_per_hour_wellhead": "1e-7",
        },
        {
            "case": "b",
            "status": "ok",
            "weight": "3",
            "fatigue_damage_per_hour_top": "6e-6",
            "fatigue_damage_per_hour_wellhead": "3e-7",
        },
    ]
    path = write_fatigue_totals(rows, tmp_path)
    assert path == tmp_path / "fatigue_totals.csv"
    with path.open() as f:
        totals = {row["location"]: row for row in csv.DictReader(f)}
    top = float(totals["top"]["damage_per_hour"])
    assert top == pytest.approx(0.25 * 2e-6 + 0.75 * 6e-6, rel=1e-15)
    assert float(totals["top"]["life_years"]) == pytest.approx(1 / (top * 8766), rel=1e-12)
    assert totals["wellhead"]["complete"] == "True"
    assert write_fatigue_totals([{"case": "a", "tension_range": 1.0}], tmp_path / "x") is None
