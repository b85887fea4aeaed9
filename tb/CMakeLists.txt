add_subdirectory(unit)
add_subdirectory(rtl)
add_subdirectory(formal)
add_subdirectory(wave)
add_subdirectory(prom)
add_subdirectory(exhaustive)
add_subdirectory(icarus)
add_subdirectory(lockstep)
add_subdirectory(bench)
add_subdirectory(render)
add_subdirectory(figures)
add_subdirectory(stability)
add_subdirectory(cost)
add_subdirectory(slurm)
add_subdirectory(fuzz)
add_subdirectory(systemc)
add_subdirectory(mutation)
add_subdirectory(install)


# The longest tests carry a COST, in the folder that defines them: ctest
# orders a run by the times of the last one in the same tree, and a fresh
# tree (CI's) has none, so it ran the tests in the order above and left the
# long fuzz replays to the end, on one core.
