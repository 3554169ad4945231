#!/usr/bin/env python3
"""A tiny benchmark's database must show our proven runs and none on the feasible twin.
check_benchmark_db.py DATABASE INFEASIBLE_EXPERIMENT FEASIBLE_EXPERIMENT"""
import sqlite3
import sys

db = sqlite3.connect(sys.argv[1])
infeasible, feasible = sys.argv[2], sys.argv[3]
label = db.execute("SELECT description FROM enums WHERE name = 'status' AND value = 9").fetchone()
assert label == ("Infeasible",), f"status 9 is labelled {label}"


def runs(experiment, where):
    return db.execute(
        "SELECT COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
        "JOIN experiments ON runs.experimentid = experiments.id "
        f"WHERE experiments.name = ? AND plannerConfigs.name LIKE '%InfeasibilityPRM%' AND ({where})",
        (experiment,)).fetchone()[0]


total = runs(infeasible, "1")
proven = runs(infeasible, "status = 9 AND proof_found = 1 AND proof_verified = 1")
twin_total = runs(feasible, "1")
twin_infeasible = runs(feasible, "status = 9 OR proof_found = 1")
print(f"{infeasible}: {proven} of {total} runs proven and verified; {feasible}: {twin_infeasible} of "
      f"{twin_total} runs INFEASIBLE")
assert total > 0 and proven == total, "every run on the infeasible scene must be a verified proof"
assert twin_total > 0 and twin_infeasible == 0, "no run on the feasible twin may be INFEASIBLE"
