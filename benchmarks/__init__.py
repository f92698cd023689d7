"""Speed against named references; run each from the repository root as
``python -m benchmarks.NAME``."""
