// placeholder
#include "robot/urdf_loader.h"
