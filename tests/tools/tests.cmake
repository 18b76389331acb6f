# The repository's own checks, run on planted trees.
imulab_add_test(tst_checknosql tools/tst_checknosql.cpp)
