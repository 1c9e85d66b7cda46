// Tests being written (issue 11).
#include <gtest/gtest.h>
