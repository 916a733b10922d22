// A fixture of structure.module_order_catches_an_upward_include: core must not include viewer.
#include "sweepwatch/viewer/live_feed.hpp"
