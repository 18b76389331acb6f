imulab_add_test(tst_allan_estimators core/analysis/allan/tst_allan_estimators.cpp)
imulab_add_test(tst_allan_statistics core/analysis/allan/tst_allan_statistics.cpp)
imulab_add_test(tst_allan_refdata core/analysis/allan/tst_allan_refdata.cpp REFDATA)
imulab_add_test(tst_allan_noisefit core/analysis/allan/tst_allan_noisefit.cpp)
# The fit's 1σ, term selection and bounds over random records (IMULAB_PROPERTY_CASES scales it).
imulab_add_test(tst_allan_noisefit_coverage core/analysis/allan/tst_allan_noisefit_coverage.cpp)
imulab_add_test(tst_cli_allan app/tst_cli_allan.cpp)
add_dependencies(tst_cli_allan imulab-cli)
