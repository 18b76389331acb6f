# Before/after comparison and verdict (issue 18): Table 6, the region's uncertainty, the criteria.
imulab_add_test(tst_comparison tst_comparison.cpp)
