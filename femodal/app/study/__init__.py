"""Studies: design screening, worn-profile studies and statistical squeal occurrence, run
serially or on dask.distributed with a resumable results store (see :mod:`.config`)."""

from .command import add_parser, run
from .config import KINDS, Study, WheelState, load_study, parse_study
from .results import StudyResults, collect, write_results
from .runner import RunStats, Task, execute_task, plan, run_study, state_basis
from .store import Store, basis_key

__all__ = [
    "KINDS",
    "Study",
    "WheelState",
    "load_study",
    "parse_study",
    "StudyResults",
    "collect",
    "write_results",
    "RunStats",
    "Task",
    "execute_task",
    "plan",
    "run_study",
    "state_basis",
    "Store",
    "basis_key",
    "add_parser",
    "run",
]
