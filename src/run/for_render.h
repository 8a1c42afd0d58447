// The run layer's interface to render/: what the renderer's figures take from run/ (the
// ballistic-limit fit and bracket that `csph plot --study --fit recht_ipson` draws). render/
// includes this header and no other of run/ (tests/layers.cmake checks the layers).
#pragma once

#include "run/ballistic.h"
