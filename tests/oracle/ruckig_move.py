"""Ruckig's time-optimal move of one axis, as the oracle scripts that compare with it ask for it.

Ruckig (pip install ruckig) is an independent solver: a jerk-limited trajectory generator.
With an infinite jerk limit it answers the double integrator's bang-bang problem too.
"""


def ruckig_trajectory(start, target, max_jerk, max_acceleration, max_velocity,
                      min_acceleration=None, min_velocity=None):
    """Ruckig's trajectory from start (position, velocity, acceleration) to target (position,
    velocity) with no acceleration left, within the limits (a minimum left out is the
    maximum's negative). None where Ruckig answers neither Working nor Finished; raises
    ImportError without ruckig, and what Ruckig raises on its own numerical failures."""
    from ruckig import InputParameter, Result, Ruckig, Trajectory

    inp = InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = ([x] for x in start)
    inp.target_position, inp.target_velocity = ([x] for x in target)
    inp.target_acceleration = [0.0]
    inp.max_jerk = [max_jerk]
    inp.max_acceleration = [max_acceleration]
    inp.max_velocity = [max_velocity]
    if min_acceleration is not None:
        inp.min_acceleration = [min_acceleration]
    if min_velocity is not None:
        inp.min_velocity = [min_velocity]
    trajectory = Trajectory(1)
    result = Ruckig(1).calculate(inp, trajectory)
    if result not in (Result.Working, Result.Finished):
        return None
    return trajectory


def ruckig_duration(*args, **kwargs):
    """The duration of ruckig_trajectory(*args, **kwargs): "missing" without ruckig, None
    where Ruckig finds no profile or raises (RuckigError when it finds none)."""
    try:
        trajectory = ruckig_trajectory(*args, **kwargs)
    except ImportError:
        return "missing"
    except Exception:  # noqa: BLE001 - Ruckig raises on its own numerical failures
        return None
    return None if trajectory is None else trajectory.duration
