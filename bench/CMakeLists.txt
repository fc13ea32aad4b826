# benchmarks: see bench_sphere_relaxation.cpp
