/// \file
/// Everything of libnbclient's public API (without the CGAL/LEDA adapters).
/// \ingroup session
#pragma once

#include "nb/animation.h"
#include "nb/camera.h"
#include "nb/color.h"
#include "nb/connect_options.h"
#include "nb/element_kind.h"
#include "nb/error.h"
#include "nb/events.h"
#include "nb/exact_point3.h"
#include "nb/graph.h"
#include "nb/ids.h"
#include "nb/log_level.h"
#include "nb/log_stream.h"
#include "nb/mesh_properties.h"
#include "nb/operator_spec.h"
#include "nb/panel.h"
#include "nb/rational.h"
#include "nb/recording.h"
#include "nb/result.h"
#include "nb/selection.h"
#include "nb/session.h"
#include "nb/snapshot.h"
#include "nb/text_properties.h"
#include "nb/vec3.h"
#include "nb/widget_value.h"
