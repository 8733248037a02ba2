#include "algorithms/mrpt/adapter_parameters.h"

namespace oabench::mrpt_adapter {

void DescribeAdapterParameters(ParameterTable& table, AdapterParameters* p) {
  table.Integer("sectors", &p->sectors, 8, 3600,
                "N: sectors of the horizontal polar scan given to MRPT (2 pi / N each)");
  table.Real("reference_distance_m", &p->reference_distance_m, 0.1, 1e3,
             "the scan's unit (m): MRPT sees distances over this, capped at 1");
  table.Real("slice_margin_m", &p->slice_margin_m, 0.0, 1e3,
             "the horizontal slice holds points within R + this (m) of the centre's height");
  table.Flag("vertical_component", &p->vertical_component,
             "1: climb or descend toward the goal's altitude beside MRPT's horizontal direction "
             "(2.5D); 0: the pure 2D adapter, horizontal only");
  table.Real("footprint_margin_m", &p->footprint_margin_m, 0.0, 10.0,
             "the footprint F = R + this (m): the disc swept in the horizontal scan, and the "
             "points within F of the vertical axis limit the vertical component");
  table.Real("vertical_security_distance_m", &p->vertical_security_distance_m, 1e-3, 1e3,
             "the vertical component slows below this clearance above/below (m), 0 at contact");
  table.Flag("mrpt_speed_cap", &p->mrpt_speed_cap,
             "1: MRPT's own desiredSpeed (a share of the top speed; 0 when ND finds no way) caps "
             "the motion law's speed; 0: the motion law's speed alone");
}

}  // namespace oabench::mrpt_adapter
