# Settings are written into the commands (f-strings), not passed as params: with a params rerun trigger every
# Snakemake run, a no-op too, imports pandas to hash them (0.35 s).
_campaigns = sorted(CAMPAIGNS) if config["campaigns"] else []


rule report:
    """The HTML reproduction report: figures with captions, claims, checks, readings, assumptions (results/report/)."""
    input:
        figures=expand("results/figures/{figure}.png", figure=sorted(FIGURES)),
        checks="results/checks/report.csv",
        derived=expand("results/derived/{s}.json", s=sorted(SCENARIOS)),
        specs=[str(FIGURES[f].path) for f in sorted(FIGURES)],
        scenarios=sorted(SCENARIOS.values()),
        documented=DOCUMENTED,
        readings=READINGS,
        code=REPORT_CODE,
        campaigns=campaign_targets() if config["campaigns"] else [],
    output:
        html="results/report/index.html",
        figures=directory("results/report/figures"),
    log:
        "results/logs/report/report.log",
    benchmark:
        "results/benchmarks/report/report.tsv"
    message:
        "Writing the reproduction report {output.html}"
    shell:
        "sdfdi report --results results --config config --html {output.html} "
        f"--chapters {' '.join(config['chapters'])} --campaigns {' '.join(_campaigns)} > {{log}} 2>&1"
