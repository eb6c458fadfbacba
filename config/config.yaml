# Global settings of the pipeline (validated by workflow/schemas/config.schema.yaml).
formats: [png, pdf]      # files written per figure
chapters: []             # subfolders of config/scenarios to build; empty = all
campaigns: false         # true: `snakemake` also runs config/campaigns/ (or build them alone: snakemake campaigns)
batch: {scenarios: 8, figures: 4}   # ids per simulation / figure job (one changed file reruns its batch)
