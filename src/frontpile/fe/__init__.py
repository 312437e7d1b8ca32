"""Finite elements for the elastic strip: structured Q4/Q8/Q9 meshes, stiffness, loads and error norms.

>>> from frontpile.fe import structured_mesh, assemble_stiffness
>>> mesh = structured_mesh(L=40.0, H=20.0, d=10.0, refine=2, element="Q8", grading=1.0)
>>> assemble_stiffness(mesh, E=5.0, nu=0.3).shape == (mesh.n_dof, mesh.n_dof)
True
"""

from .assemble import (
    QuadratureField,
    assemble_stiffness,
    body_force_load,
    edge_traction_load,
    elasticity_matrix,
    energy_error,
    evaluate,
    interpolate,
    l2_error,
    lame_parameters,
)
from .elements import EDGES, ELEMENTS, edge_shape_functions, gauss_rule, gauss_rule_1d, shape_functions
from .mesh import Mesh, row_heights, structured_mesh

__all__ = [
    "EDGES",
    "ELEMENTS",
    "Mesh",
    "QuadratureField",
    "assemble_stiffness",
    "body_force_load",
    "edge_shape_functions",
    "edge_traction_load",
    "elasticity_matrix",
    "energy_error",
    "evaluate",
    "gauss_rule",
    "gauss_rule_1d",
    "interpolate",
    "l2_error",
    "lame_parameters",
    "row_heights",
    "shape_functions",
    "structured_mesh",
]
