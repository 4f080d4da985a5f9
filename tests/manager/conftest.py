"""Manager tests run the real manager, prompts, confidence code, trees and RAMI world; only the neural
planner is replaced by a rule model (``rule_model.RuleModel``) so that each path is reached on purpose."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
