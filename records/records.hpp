// Everything records/ offers, for callers that want the whole ground-motion toolbox.
#pragma once
#include "records/baseline.hpp"
#include "records/generators.hpp"
#include "records/integrate.hpp"
#include "records/interpolate.hpp"
#include "records/readers.hpp"
#include "records/record.hpp"
#include "records/resample.hpp"
#include "records/response_spectrum.hpp"
#include "records/scaling.hpp"
#include "records/support_motion.hpp"
#include "records/time_series.hpp"
#include "records/units.hpp"
