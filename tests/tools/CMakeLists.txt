# The repository's own checks (tools/), run on planted trees.
imulab_add_test(tst_checknosql tst_checknosql.cpp)
