"""The dataset builder of thesis 4.3.1, and the external test-file format.

``build_dataset`` turns ``spec.dataset`` into train / validation / test records; ``write_dataset``
writes them atomically; ``read_test_file`` and ``case_to_prompt`` read external test cases and build
their prompts exactly as the manager does.
"""

from __future__ import annotations

from .builder import SPLITS, Dataset, build_dataset, dataset_hash
from .records import Record, to_json_line, to_jsonl
from .stats import DatasetStats, format_summary
from .testfile import Case, case_to_prompt, parse_case, read_test_file
from .writer import DATASET_FILES, write_dataset

__all__ = [
    "DATASET_FILES",
    "SPLITS",
    "Case",
    "Dataset",
    "DatasetStats",
    "Record",
    "build_dataset",
    "case_to_prompt",
    "dataset_hash",
    "format_summary",
    "parse_case",
    "read_test_file",
    "to_json_line",
    "to_jsonl",
    "write_dataset",
]
