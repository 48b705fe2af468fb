"""Figures of a paper's schemes (stub until the basic limit functions are drawn)."""
from __future__ import annotations


def paper_figures(audit, problems: list[str]) -> list[dict]:
    return []


def pdf_figures(audit, folder, problems: list[str]) -> list[dict]:
    return []
