"""Reports from run folders: the paper's tables, CSV, figures and a browsable HTML report.

Entry points: `python -m csp.report PATH...` and `csp.report.build.write_report(paths, out)`.
"""
