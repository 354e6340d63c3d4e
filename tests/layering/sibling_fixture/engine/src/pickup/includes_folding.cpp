// A fixture for the include_rules test: a pick-up source that includes the folding group, which must fail.
#include "weft/engine/folding/fold_plan.hpp"
