// The same strategy and planner as a plug-in: bboe --plugin libbest_few_plugin.so plan ...
#include "best_few.h"
#include "strategies/plugins.h"

BBOE_PLUGIN { best_few::registerBestFew(); }
