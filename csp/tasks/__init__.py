"""Benchmark task families: one package per family, registered by name; the contract, registry, spec store and freezing are the modules beside them (see base.py)."""
