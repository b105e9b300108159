"""Cohorts: many patients at once, for research and clinic audits (no Qt).

`batch` computes a CSV of sheet rows on every core and resumes after an interruption;
`series` turns a batch output or the patient database into one volume-over-time line per
patient, normalised so that people of different heights compare.
"""
