"""Many runs: batch specifications, the batch engine with its one process pool, committed
results and their reproduction, summaries with intervals, tuning and fleet sizing."""
