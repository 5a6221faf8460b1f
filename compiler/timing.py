"""The mission in whole time steps: every duration converted once (mission model §2).

Durations are written in seconds; the state spaces, the simulator's world, the PRISM export
and the memory estimate all work in steps of Δ = `time_step`, each duration rounded up
(`DurationDist.steps`). `Discretised` does that conversion once per mission and keeps the
results, so every consumer reads the same step distributions.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import model as m

StepDist = tuple[np.ndarray, np.ndarray]  # (steps, probabilities), steps ascending


def _frozen(dist: StepDist) -> StepDist:
    """Shared by every consumer, so nobody may change it in place."""
    for array in dist:
        array.flags.writeable = False
    return dist


@dataclass(frozen=True, eq=False)
class Discretised:
    """Step distributions of a mission's edges and services.

    >>> from uvcheck.compiler.model import DurationDist
    >>> DurationDist((4.0, 5.0, 12.0), (0.5, 0.25, 0.25)).steps(5.0)[0].tolist()
    [1, 3]
    """

    mission: m.Mission
    edges: tuple[StepDist, ...]
    _services: dict = field(default_factory=dict, repr=False)

    @classmethod
    def of(cls, mission: m.Mission) -> "Discretised":
        return cls(mission, tuple(_frozen(e.travel.steps(mission.time_step))
                                for e in mission.edges))

    def service(self, task: m.Task, low: int, high: int, difficulty: int | None) -> StepDist:
        """(steps, probs) of serving `task` from level low to high at `difficulty`; None:
        averaged over the location's difficulty distribution (the ND models)."""
        key = (task, low, high, difficulty)
        if key not in self._services:
            self._services[key] = _frozen(self._service(task, low, high, difficulty))
        return self._services[key]

    def _service(self, task: m.Task, low: int, high: int, difficulty: int | None) -> StepDist:
        service = self.mission.services[task.service]
        step = self.mission.time_step
        if difficulty is not None:
            return service.duration(low, high, difficulty).steps(step)
        parts = [(service.duration(low, high, d).steps(step), weight)
                 for d, weight in enumerate(task.difficulty) if weight > 0]
        unique, inverse = np.unique(np.concatenate([s for (s, _), _ in parts]),
                                    return_inverse=True)
        merged = np.zeros(len(unique))
        np.add.at(merged, inverse, np.concatenate([p * w for (_, p), w in parts]))
        return unique, merged

    @property
    def longest(self) -> float:
        """The longest duration written in the mission, in (fractional) steps."""
        durations = [d for s in self.mission.services.values() for dists in s.durations.values()
                     for d in dists]
        return max([1] + [max(d.seconds) for d in durations]
                   + [max(e.travel.seconds) for e in self.mission.edges]) / self.mission.time_step
