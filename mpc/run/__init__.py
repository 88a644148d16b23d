"""The closed loop: runner, pushes, logs, summary and run directories."""
