from typing import Any

import numpy as np
from numpy.typing import NDArray

def configure(cls: type, n_flags: int, messages: tuple[str, ...], /) -> None: ...
def solve(address: int, params: Any, T: Any, K: int, seed: Any, /) -> Any: ...
def solve_many(
    address: int,
    params: Any,
    T: Any,
    seed: Any,
    q: Any,
    flags: Any,
    deviation: Any,
    status: Any,
    n_threads: int,
    /,
) -> None: ...

kernels: dict[str, tuple[int, int]]

# bind_selection.c, bind_targets.c, bind_path.c (main's bindings; arrays checked in C)
def nearest_many(*args: Any) -> None: ...
def follow(*args: Any) -> int: ...
def inverse_targets(
    T: Any, length_scale: float, out: Any, deviation: Any, status: Any, /
) -> None: ...
def evaluate_poses(
    position_control: Any, rotation_control: Any, binomial: Any, segment: Any, t: Any, out: Any, /
) -> None: ...
def quaternions_from_matrices(R: Any, out: Any, /) -> None: ...

# bind_chain.c: forward kinematics and Jacobians of a packed chain (screwik/_chain.py)
def fk_one(C: NDArray[np.float64], q: NDArray[np.float64], /) -> NDArray[np.float64] | None: ...
def fk_batch(
    C: NDArray[np.float64], q: NDArray[np.float64], n_threads: int, /
) -> NDArray[np.float64]: ...
def jacobian_batch(
    C: NDArray[np.float64], q: NDArray[np.float64], n_threads: int, /
) -> NDArray[np.float64]: ...
def least_sensitive_direction(J: NDArray[np.float64], out: NDArray[np.float64], /) -> float: ...

# refined.c: the compiled refinement of calibrated arms (screwik/solvers/refined.py)
def refine_many(
    P: NDArray[np.float64],
    T: NDArray[np.float64],
    q: NDArray[np.float64],
    flags: NDArray[np.bool_],
    met: NDArray[np.bool_],
    n_threads: int,
    /,
) -> None: ...
def refine_and_widen(
    P: NDArray[np.float64],
    T: NDArray[np.float64],
    q: NDArray[np.float64],
    q_ideal: NDArray[np.float64],
    flags: NDArray[np.bool_],
    met: NDArray[np.bool_],
    q_out: NDArray[np.float64],
    flags_out: NDArray[np.bool_],
    /,
) -> int: ...
def widen(
    P: NDArray[np.float64],
    q: NDArray[np.float64],
    q_ideal: NDArray[np.float64],
    flags: NDArray[np.bool_],
    met: NDArray[np.bool_],
    q_out: NDArray[np.float64],
    flags_out: NDArray[np.bool_],
    doubtful: NDArray[np.bool_],
    /,
) -> None: ...
def polish(
    P: NDArray[np.float64],
    T: NDArray[np.float64],
    q: NDArray[np.float64],
    flags: NDArray[np.bool_],
    met: NDArray[np.bool_],
    poses: NDArray[np.intp],
    slots: NDArray[np.intp],
    candidates: NDArray[np.float64],
    /,
) -> None: ...
