$schema: "https://json-schema.org/draft/2020-12/schema"
$id: "study.schema.yaml"
description: >
  A parametric study of your own (docs/study.md), run by `make study STUDY=<file>` into
  results/studies/<name>/. Parameter names, value checks and the scene keys' defaults are those of
  the paper's scenes: they are referenced from config.schema.yaml (written once, there).
  frontpile.study.load_study checks a study file against this schema, then every point with
  frontpile.make_params, before any job exists.
type: object
additionalProperties: false
required: [name]
anyOf:
  - {required: [grid]}
  - {required: [points]}
properties:
  name:
    type: string
    pattern: "^[A-Za-z][A-Za-z0-9_-]*$"
    description: the study's folder under results/studies/ and the stem of its figure
  description: {type: string, default: ""}
  params:
    $ref: "config.schema.yaml#/$defs/param_values"
    description: fixed parameters of every point, on top of config/config.yaml's `model:` block
  grid:
    $ref: "config.schema.yaml#/$defs/grid_values"
    minProperties: 1
    description: varied parameters; the points are the Cartesian product of the lists
  points:
    type: array
    minItems: 1
    items: {$ref: "config.schema.yaml#/$defs/param_values"}
    description: explicit points (each on top of `params`), added after the grid's
  trajectories: {$ref: "config.schema.yaml#/$defs/scene/properties/trajectories"}
  batch_size: {$ref: "config.schema.yaml#/$defs/scene/properties/batch_size"}
  u_max: {$ref: "config.schema.yaml#/$defs/scene/properties/u_max"}
  stop_after_peaks: {$ref: "config.schema.yaml#/$defs/scene/properties/stop_after_peaks"}
  min_phase4_peaks: {$ref: "config.schema.yaml#/$defs/scene/properties/min_phase4_peaks"}
  record: {$ref: "config.schema.yaml#/$defs/scene/properties/record"}
  engine:
    $ref: "config.schema.yaml#/properties/engine"
    description: "simulator engine of every trajectory (default: config/config.yaml engine)"
  solver:
    $ref: "config.schema.yaml#/properties/solver"
    description: "the exact engine's store: auto, dense or banded (default: config/config.yaml solver)"
  plot:
    type: object
    additionalProperties: false
    description: the sweep figure; every key optional (defaults from the varied parameters)
    properties:
      x: {type: string, description: varied parameter on the x axis}
      y:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string}
        description: statistics, one panel each (frontpile.study.STATISTICS)
      hue: {type: [string, "null"], description: varied parameter of the line colour}
      panels: {type: [string, "null"], description: varied parameter of the panel rows}
      logx: {type: [boolean, "null"], description: "log x axis (null: when the values span 20x or more)"}
