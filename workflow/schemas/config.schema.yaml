$schema: "https://json-schema.org/draft/2020-12/schema"
description: Global pipeline settings (config/config.yaml)
type: object
additionalProperties: false
properties:
  formats:
    type: array
    items: {enum: [png, pdf]}
    default: [png, pdf]
    contains: {const: png}
  chapters:
    type: array
    items: {type: string, pattern: "^ch[0-9]+$"}
    default: []
  campaigns:
    type: boolean
    default: false
    description: rule all also builds the robustness campaigns of config/campaigns/ (results/campaigns/)
  batch:
    type: object
    additionalProperties: false
    default: {}
    description: >-
      ids per job. A job pays 0.4-0.8 s of imports (numpy, scipy, pyarrow, jsonschema; matplotlib and its PDF
      backend), shared by its batch; one changed scenario or figure spec reruns its batch (1 = a job per id,
      for a cluster with many cores)
    properties:
      scenarios: {type: integer, minimum: 1, default: 8, description: scenarios of one chapter per simulation job}
      figures: {type: integer, minimum: 1, default: 4, description: figures of one chapter per figure job}
required: [formats]
