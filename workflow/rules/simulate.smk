# One job simulates a batch of consecutive scenarios of one chapter (config.yaml batch.scenarios, 8: a job pays
# ~0.4 s of imports: numpy, scipy.linalg, jsonschema, pyarrow), writing each scenario's trace (all its runs)
# and derived quantities. A changed scenario, or a changed module of its runner or plant, reruns its batch only.
for _batch, _ids in SCENARIO_BATCHES.items():

    rule:
        name:
            f"simulate_{_batch}"
        input:
            scenarios=[SCENARIOS[s] for s in _ids],
            code=simulation_code(_ids),
        output:
            traces=[f"results/traces/{s}.parquet" for s in _ids],
            derived=[f"results/derived/{s}.json" for s in _ids],
        resources:
            mem_mb=4000,  # a Slurm job's request (workflow/profiles/slurm); locally no limit is set
            runtime=30,
        log:
            f"results/logs/simulate/{_batch}.log",
        benchmark:
            f"results/benchmarks/simulate/{_batch}.tsv"
        message:
            f"Simulating scenarios {', '.join(_ids)}"
        shell:
            "sdfdi simulate {input.scenarios} --trace {output.traces} --derived {output.derived} > {log} 2>&1"
