"""The compiled core, screwik._onepose: every C kernel (src/screwik/_core/*.c) and its Python
binding (src/screwik/_onepose.c). The rest of the build is declared in pyproject.toml.

The core is compiled at install with the machine's C compiler (C11, in seconds): there is no
just-in-time compilation at run time. A machine without a C compiler installs from a wheel
(built per platform, see the README's design notes); from source it cannot install.

``src/screwik/_core/tolerances.h`` is written here from ``screwik/tolerances.py``, the one place
tolerances live, so that the C kernels and Python read the same numbers; likewise
``_core/<family>_fields.h`` from a family's ``_FIELDS`` (the layout of the packed parameter vector
its Python module writes), so that its C kernel reads the fields where Python put them.
"""

import ast
from pathlib import Path

import numpy
from setuptools import Extension, setup

HERE = Path(__file__).parent
CORE = HERE / "src" / "screwik" / "_core"


def write_tolerances_header() -> None:
    """``_core/tolerances.h``: each ``NAME: Final[float] = value`` of tolerances.py as a macro."""
    tree = ast.parse((HERE / "src" / "screwik" / "tolerances.py").read_text())
    lines = [
        "/* Written by setup.py from screwik/tolerances.py (the one place tolerances live). */",
        "#ifndef SCREWIK_TOLERANCES_H",
        "#define SCREWIK_TOLERANCES_H",
    ]
    for node in tree.body:
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            value = ast.literal_eval(node.value)
            lines.append(f"#define {node.target.id} {float(value)!r}")
    lines.append("#endif")
    text = "\n".join(lines) + "\n"
    header = CORE / "tolerances.h"
    if not header.exists() or header.read_text() != text:
        header.write_text(text)


#: The families whose C kernel reads a packed parameter vector laid out by the literal tuple
#: ``_FIELDS`` of ``(name, size)`` in ``screwik/solvers/<family>.py``.
FIELD_FAMILIES = ("offset_wrist", "spherical_wrist", "ur_type")


def write_fields_header(family: str) -> None:
    """``_core/<family>_fields.h``: the offset of each field of ``_FIELDS`` in the packed vector,
    named as the Python module names it (the field's name in capitals), and the total size."""
    tree = ast.parse((HERE / "src" / "screwik" / "solvers" / f"{family}.py").read_text())
    fields = None
    for node in tree.body:
        if isinstance(node, ast.Assign) and [getattr(t, "id", None) for t in node.targets] == [
            "_FIELDS"
        ]:
            fields = ast.literal_eval(node.value)
    if fields is None:
        raise RuntimeError(f"screwik/solvers/{family}.py has no literal _FIELDS")
    guard = f"SCREWIK_{family.upper()}_FIELDS_H"
    lines = [
        f"/* Written by setup.py from _FIELDS of screwik/solvers/{family}.py: where each field of",
        " * the packed parameter vector starts. */",
        f"#ifndef {guard}",
        f"#define {guard}",
        "enum {",
    ]
    offset = 0
    for name, size in fields:
        lines.append(f"    {name.upper()} = {offset}, /* {name}: {size} */")
        offset += size
    lines += [f"    {family.upper()}_N_PARAMS = {offset}", "};", "#endif"]
    text = "\n".join(lines) + "\n"
    header = CORE / f"{family}_fields.h"
    if not header.exists() or header.read_text() != text:
        header.write_text(text)


write_tolerances_header()
for family in FIELD_FAMILIES:
    write_fields_header(family)

setup(
    ext_modules=[
        Extension(
            "screwik._onepose",
            ["src/screwik/_onepose.c", *sorted(str(p.relative_to(HERE)) for p in CORE.glob("*.c"))],
            include_dirs=[numpy.get_include(), str(CORE.relative_to(HERE))],
            depends=sorted(str(p.relative_to(HERE)) for p in CORE.glob("*.h")),
            # -ffp-contract=off: no fused multiply-adds, so results do not depend on the CPU the
            # wheel runs on; -fno-math-errno: sqrt inlined (no kernel reads errno);
            # -fno-trapping-math: no kernel reads the floating-point exception flags, so selects
            # between computed values stay selects (the branch-free loop of vec3.h's fast_atan2
            # vectorises instead of mispredicting a branch per angle: half an offset-wrist pose's
            # time); the values computed are the same.
            extra_compile_args=[
                "-std=c11",
                "-O3",
                "-ffp-contract=off",
                "-fno-math-errno",
                "-fno-trapping-math",
                # no SLP vectorisation: GCC 12 fuses the complex-multiplication shape
                # (a c − b d, b c + a d) into vfmaddsub in the FMA clones of multiversion.h,
                # despite -ffp-contract=off, so the AVX2 and AVX-512 clones gave other numbers
                # than the baseline (and than numba). Loops still vectorise (the angle loop).
                "-fno-tree-slp-vectorize",
                "-pthread",
            ],
            extra_link_args=["-pthread"],
        )
    ]
)
