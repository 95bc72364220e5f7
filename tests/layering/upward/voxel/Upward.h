#pragma once
// A file of a low layer that includes a higher one: the layering check must refuse it.
#include "core/io/Fine.h"
