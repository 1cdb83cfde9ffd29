"""The one C extension, screwik._onepose (see src/screwik/_onepose.c); the rest of the build is
declared in pyproject.toml.

The extension is optional: where it cannot be compiled (no C compiler), the install goes on
without it and a one-pose ``robot.ik(T)`` takes the Python face (about 0.5 µs slower; the
results are the same, bit for bit).
"""

import numpy
from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension(
            "screwik._onepose",
            ["src/screwik/_onepose.c"],
            include_dirs=[numpy.get_include()],
            optional=True,
        )
    ]
)
