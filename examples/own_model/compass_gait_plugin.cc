// The plugin's entry point: registers the compass gait (compass_gait.h) as "compass_gait".
#include <gaitcont/register_model.h>

#include "compass_gait.h"

GAITCONT_PLUGIN(registry) {
  gaitcont::RegisterModel<own_model::CompassGait>(
      registry,
      "compass-gait biped: two legs with point masses, a point mass at the hip, on a "
      "slope [Goswami, Thuilot and Espiau 1996] (plugin example, examples/own_model)");
}
