"""Pieces shared by the optimisation solvers' result types (:mod:`.qp`, :mod:`.simplex`)."""

from __future__ import annotations

from typing import ClassVar

OPTIMAL = 0   # the status code every solver uses for an optimal point


class SolverStatus:
    """Mixin for a result dataclass with an integer ``status`` field (0 = optimal).

    The subclass names its statuses in the class statement:
    ``class LPResult(SolverStatus, names=STATUS_NAMES)``.
    """

    status: int
    _status_names: ClassVar[tuple[str, ...]] = ()

    def __init_subclass__(cls, names: tuple[str, ...] = (), **kwargs) -> None:
        super().__init_subclass__(**kwargs)
        if names:
            cls._status_names = tuple(names)

    @property
    def status_name(self) -> str:
        """The status as a word, e.g. ``"optimal"`` or ``"infeasible"``."""
        return self._status_names[self.status]

    @property
    def success(self) -> bool:
        return self.status == OPTIMAL
