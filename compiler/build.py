"""Mission + variant + horizon → TimedMDP, and properties → engine queries."""
from __future__ import annotations

from dataclasses import dataclass

from uvcheck.engine.query import Query
from uvcheck.engine.timed import TimedMDP

from . import model as m
from .errors import ModelError
from .free_navigation import build_free_navigation
from .labels import target_of
from .variants import NavigationMode, ServiceMode, Variant

SUPPORTED = {"I-AD-FN", "I-ST-FN", "I-ND-FN"}


@dataclass(frozen=True, eq=False)
class CompiledModel:
    """A mission compiled for one variant and horizon."""

    mission: m.Mission
    variant: Variant
    horizon_steps: int
    mdp: TimedMDP

    def query(self, prop: m.Property) -> Query:
        target = target_of(prop.target, self.mdp.factors, self.mission.time_step)
        reward = self.mdp.rewards[prop.reward] if prop.kind == "R" else None
        return Query(prop.kind, prop.direction, target, reward)


def check_variant(mission: m.Mission, variant: Variant) -> None:
    if variant.name not in SUPPORTED:
        raise ModelError(f"model variant {variant} is not yet supported (supported: "
                         f"{', '.join(sorted(SUPPORTED))})", mission.variant_pos)
    needed = []
    for service in mission.services.values():
        if variant.service is ServiceMode.INCREMENTAL:
            needed = [(l, l + 1) for l in range(service.max_level)]
        missing = [f"{a} -> {b}" for a, b in needed if (a, b) not in service.durations]
        if missing:
            raise ModelError(f"service {service.name!r} has no durations for "
                             f"{', '.join(missing)}, which {variant} needs", service.pos)


def build(mission: m.Mission, horizon_steps: int, variant: Variant | None = None) -> CompiledModel:
    """Compile `mission` for `variant` (default: the model's planner block)."""
    variant = variant or mission.variant
    check_variant(mission, variant)
    if horizon_steps < 0:
        raise ModelError("the horizon must not be negative")
    if variant.navigation is NavigationMode.FREE:
        mdp = build_free_navigation(mission, variant, horizon_steps)
    else:  # pragma: no cover - guarded by SUPPORTED
        raise ModelError(f"{variant} is not yet supported")
    return CompiledModel(mission, variant, horizon_steps, mdp)
