# validation: plane-section analysis of RC sections, to check the solver's pushover results
# against (docs/validation.md). The standard library only, nothing of ours, so that the check is
# independent of what it checks; hence the repository root as include path instead of mdem_common.
add_library(mdem_validation STATIC section_analysis.cpp)
target_include_directories(mdem_validation PUBLIC ${PROJECT_SOURCE_DIR})
