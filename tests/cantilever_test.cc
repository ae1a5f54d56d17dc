#include "model/cantilever.h"
#include <gtest/gtest.h>
TEST(Cantilever, Placeholder) { SUCCEED(); }
