# One job draws a batch of consecutive figures of one chapter (config.yaml batch.figures, 4: a job pays ~0.6 s of
# imports and warm-up: numpy, matplotlib, pyarrow, fonts), so one changed spec redraws at most 4 figures.
# Figure jobs only read traces, derived quantities and the documented values: restyling never reruns a simulation.
# Events (fault onset, alarm, ...) come from the derived file of every scenario a figure draws. A figure notes its
# documented claims that are not reproduced, checked in the job itself (the check rule's comparison) from the
# derived files of their scenarios: a chapter's figures are drawn as soon as its simulations are done.
from snakemake.io import report as in_report  # (a line starting with `report` would be the report: directive)


def _figure_outputs(ids):
    return [
        in_report(
            f"results/figures/{fid}.{ext}",
            caption="../report/figure.rst",
            category="Thesis figures",
            subcategory=f"Chapter {FIGURES[fid].chapter[2:]}",
            labels=figure_labels(fid, ext),
        )
        for fid in ids
        for ext in config["formats"]
    ]


def figure_labels(fid, ext):
    spec = FIGURES[fid].spec
    scenarios = sorted(set(FIGURES[fid].traces) | set(FIGURES[fid].derived))
    return {"figure": f"Fig. {fid[3:].replace('_', '.')}", "format": ext, "caption": spec["caption"],
            "scenarios": ", ".join(scenarios) or "schematic"}


for _batch, _ids in FIGURE_BATCHES.items():

    rule:
        name:
            f"figures_{_batch}"
        input:
            specs=[str(FIGURES[f].path) for f in _ids],
            traces=sorted({f"results/traces/{s}.parquet" for f in _ids for s in FIGURES[f].traces}),
            derived=sorted({f"results/derived/{s}.json" for f in _ids
                            for s in (*FIGURES[f].derived, *FIGURES[f].traces, *PROJECT.claims.get(f, ()))}),
            documented=[str(p) for p in PROJECT.documented_for(_ids)],
            code=FIGURE_CODE,
        output:
            _figure_outputs(_ids),
        log:
            f"results/logs/figures/{_batch}.log",
        benchmark:
            f"results/benchmarks/figures/{_batch}.tsv"
        message:
            f"Drawing figures {', '.join(_ids)}"
        shell:
            "sdfdi figure {input.specs} --traces results/traces --derived results/derived "
            "--documented {input.documented} --outdir results/figures "
            f"--formats {' '.join(config['formats'])} > {{log}} 2>&1"
