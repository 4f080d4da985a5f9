"""Experiments of thesis 6.6.1 on the Zeno simulator: SLM manager vs rule-based manager."""
