# mobmanip_sim: model loading (urdfdom, assimp), worlds (tinyxml2), ODE simulation, controllers, telemetry.
