"""Benchmarks: scalable system families, our pipeline against ``LagrangesMethod`` (issue 6)."""
