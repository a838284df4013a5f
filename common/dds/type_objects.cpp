#include "common/dds/type_objects.hpp"

#include <mutex>

#include "coilsTypeObject.h"
#include "commandTypeObject.h"
#include "commonTypeObject.h"
#include "controllerTypeObject.h"
#include "poseTypeObject.h"
#include "referenceTypeObject.h"
#include "sensorTypeObject.h"
#include "systemTypeObject.h"

namespace mf::dds {

void register_type_objects() {
  static std::once_flag once;
  std::call_once(once, [] {
    registercommonTypes();
    registersensorTypes();
    registerposeTypes();
    registerreferenceTypes();
    registercoilsTypes();
    registercontrollerTypes();
    registersystemTypes();
    registercommandTypes();
  });
}

}  // namespace mf::dds
