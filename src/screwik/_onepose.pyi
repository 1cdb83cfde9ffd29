from typing import Any

kernels: dict[str, tuple[int, int]]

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

# bind_selection.c, bind_targets.c, bind_path.c
def nearest_many(*args: Any) -> Any: ...
def follow(*args: Any) -> Any: ...
def inverse_targets(
    T: Any, length_scale: float, out: Any, deviation: Any, status: Any, /
) -> None: ...
def evaluate_poses(*args: Any) -> Any: ...
def quaternions_from_matrices(*args: Any) -> Any: ...

# bind_subproblems.c: the batched sp1..sp4 of screwik.subproblems, and an sp3's constants
def sp1_many(p: Any, q: Any, k: Any, rtol: float, theta: Any, ls: Any, inf: Any, /) -> None: ...
def sp2_many(
    p: Any, q: Any, k1: Any, k2: Any, rtol: float, theta: Any, ls: Any, inf: Any, /
) -> None: ...
def sp3_many(
    p: Any, q: Any, k: Any, delta: Any, rtol: float, theta: Any, ls: Any, inf: Any, /
) -> None: ...
def sp4_many(
    h: Any, p: Any, k: Any, d: Any, rtol: float, theta: Any, ls: Any, inf: Any, /
) -> None: ...
def sp3_setup(
    p: tuple[float, float, float], q: tuple[float, float, float], k: tuple[float, float, float], /
) -> tuple[float, float, float, float, float, float]: ...

# bind_sp56.c: the batched real roots of screwik._poly, sp5 and sp6 of screwik.subproblems
def real_roots(coefficients: Any, touch: float, roots: Any, count: Any, path: int, /) -> None: ...
def sp5_many(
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
    ls: Any,
    inf: Any,
    /,
) -> None: ...
def sp6_many(
    h: Any, k: Any, p: Any, d: Any, rtol: float, theta: Any, count: Any, ls: Any, inf: Any, /
) -> None: ...
