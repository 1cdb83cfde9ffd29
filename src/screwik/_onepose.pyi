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

kernels: dict[str, tuple[int, int]]
