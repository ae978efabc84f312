#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Runs the five-line h5py recipe of docs/results-format.md on a results file and checks what it read, so
# that the documentation cannot drift from the files seacable writes. Usage: read_results.py DOC FILE
import re
import sys

doc_path, results_path = sys.argv[1], sys.argv[2]
with open(doc_path, encoding="utf-8") as doc:
    recipe = re.findall(r"```python\n(.*?)```", doc.read(), re.S)[0]
assert len(recipe.strip().splitlines()) == 5, "the recipe in the docs is promised to be five lines"
namespace = {}
exec(recipe.replace('"results.h5"', repr(results_path)), namespace)

provenance, runs = namespace["provenance"], namespace["runs"]
expected = {"format", "format_version", "seacable_version", "git_describe", "input_file", "input_text",
            "command_line", "host", "start_time_utc", "end_time_utc", "mpi_ranks", "threads"}
assert set(provenance) == expected, sorted(set(provenance) ^ expected)
assert provenance["format"] == "seacable-results" and provenance["format_version"] == 1
assert provenance["mpi_ranks"] == 8 and provenance["threads"] == 16
assert provenance["input_text"].startswith("[study]")
assert runs.dtype.names == ("run_id", "max_tension", "status"), runs.dtype
assert runs["run_id"].tolist() == [0, 1] and runs["max_tension"].tolist() == [1.5e5, 2.5e5]
assert [status.decode() for status in runs["status"]] == ["ok", "diverged"]
print("read_results.py: the recipe in", doc_path, "reads", results_path)
