magfloor_idl_library(magfloor_idl IDLS
  common.idl sensor.idl pose.idl reference.idl coils.idl controller.idl system.idl command.idl)
