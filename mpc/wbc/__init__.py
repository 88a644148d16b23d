"""Whole-body control: turning the walking controller's plan into joint torques."""
