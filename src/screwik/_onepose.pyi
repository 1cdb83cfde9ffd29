from typing import Any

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
def real_roots(coefficients: Any, touch: float, roots: Any, count: Any, path: int, /) -> None: ...
def sp5(
    p0: Any,
    p1: Any,
    p2: Any,
    p3: Any,
    k1: Any,
    k2: Any,
    k3: Any,
    rtol: float,
    theta: Any,
    count: Any,
    least_squares: Any,
    infinite: Any,
    /,
) -> None: ...
def sp6(
    h: Any,
    k: Any,
    p: Any,
    d: Any,
    rtol: float,
    theta: Any,
    count: Any,
    least_squares: Any,
    infinite: Any,
    /,
) -> None: ...

kernels: dict[str, tuple[int, int]]

# selection (_core/bind_selection.c)
def nearest_many(
    q: Any,
    valid: Any,
    exact: Any,
    ref: Any,
    lower: Any,
    upper: Any,
    weights: Any,
    out_q: Any,
    out_rep: Any,
    out_slot: Any,
    /,
) -> None: ...
def follow(
    q: Any,
    valid: Any,
    exact: Any,
    singular: Any,
    lower: Any,
    upper: Any,
    weights: Any,
    reference: Any,
    first: int,
    reseeded: Any,
    out_q: Any,
    out_slot: Any,
    free_slot: Any,
    out_limit: Any,
    /,
) -> int: ...

# targets of the reversed solvers (_core/bind_targets.c)
def inverse_targets(
    T: Any, length_scale: float, out: Any, deviation: Any, status: Any, /
) -> None: ...

# paths (_core/bind_path.c)
def evaluate_poses(
    position_control: Any, rotation_control: Any, binomial: Any, segment: Any, t: Any, out: Any, /
) -> None: ...
def quaternions_from_matrices(R: Any, out: Any, /) -> None: ...
