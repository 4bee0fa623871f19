"""Shipped data: wheel and rail profiles (profiles/) and rail outlines (rails/), SI units."""
