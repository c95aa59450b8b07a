# Benchmarks (programs, not tests)
