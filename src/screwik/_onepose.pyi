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
