"""Lean time-domain solvers that check the theory's predictions."""
