"""Independent numeric oracles.

Nothing here shares code with the exact path (no import of exgen.engine or any other exgen
package: the modules import only each other, relatively): each check recomputes its answer
another way -- floating-point polynomial roots (numpy; mpmath where precision matters) and
python-control (feedback, dcgain, simulation) -- so that an error in the exact engine
cannot hide behind the same error in its check.

- ``roots``: root counts of a polynomial (RHP, axis, LHP), roots symmetric about the origin,
  the first special case of a plain Routh array;
- ``ranges``: the stable set of a gain K and its axis crossings;
- ``loops``: closed loops, steady-state errors, PD/PID and disturbances (python-control);
- ``specs``: second-order step-response specifications, simulated.
"""

from .loops import (
    oracle_disturbance,
    oracle_ess,
    oracle_loop_stability,
    oracle_pd_loop,
    oracle_pid,
    python_control,
    simulate_final_value,
)
from .ranges import (
    StabilityCheck,
    axis_frequencies_numeric,
    check_crossings,
    check_stability_set,
)
from .roots import (
    NumericCounts,
    OracleInconclusive,
    count_roots_numeric,
    routh_first_event,
    symmetric_roots_numeric,
)
from .specs import desired_poles, oracle_step_specs, step_specs_batch

__all__ = [
    "NumericCounts",
    "OracleInconclusive",
    "StabilityCheck",
    "axis_frequencies_numeric",
    "check_crossings",
    "check_stability_set",
    "count_roots_numeric",
    "desired_poles",
    "oracle_disturbance",
    "oracle_ess",
    "oracle_loop_stability",
    "oracle_pd_loop",
    "oracle_pid",
    "oracle_step_specs",
    "python_control",
    "routh_first_event",
    "simulate_final_value",
    "step_specs_batch",
    "symmetric_roots_numeric",
]
