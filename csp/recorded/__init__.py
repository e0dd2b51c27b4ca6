"""Answers recorded elsewhere (PlanBench's published LLM runs, any harness's JSONL), judged by csp's own rules."""
