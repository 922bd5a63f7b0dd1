# Label classes of dynalabel: the SemanticKITTI ids and colours (RGB here; SemanticKITTI's own
# yaml stores BGR), plus the LiDAR-MOS pair 9 "static" / 251 "moving".
# moving: true marks the classes that count as dynamic in every metric (251..259).
classes:
  - {id: 0,   name: unlabeled,            color: [0, 0, 0]}
  - {id: 1,   name: outlier,              color: [255, 0, 0]}
  - {id: 9,   name: static,               color: [160, 160, 160]}
  - {id: 10,  name: car,                  color: [100, 150, 245]}
  - {id: 11,  name: bicycle,              color: [100, 230, 245]}
  - {id: 13,  name: bus,                  color: [100, 80, 250]}
  - {id: 15,  name: motorcycle,           color: [30, 60, 150]}
  - {id: 16,  name: on-rails,             color: [0, 0, 255]}
  - {id: 18,  name: truck,                color: [80, 30, 180]}
  - {id: 20,  name: other-vehicle,        color: [0, 0, 255]}
  - {id: 30,  name: person,               color: [255, 30, 30]}
  - {id: 31,  name: bicyclist,            color: [255, 40, 200]}
  - {id: 32,  name: motorcyclist,         color: [150, 30, 90]}
  - {id: 40,  name: road,                 color: [255, 0, 255]}
  - {id: 44,  name: parking,              color: [255, 150, 255]}
  - {id: 48,  name: sidewalk,             color: [75, 0, 75]}
  - {id: 49,  name: other-ground,         color: [175, 0, 75]}
  - {id: 50,  name: building,             color: [255, 200, 0]}
  - {id: 51,  name: fence,                color: [255, 120, 50]}
  - {id: 52,  name: other-structure,      color: [255, 150, 0]}
  - {id: 60,  name: lane-marking,         color: [150, 255, 170]}
  - {id: 70,  name: vegetation,           color: [0, 175, 0]}
  - {id: 71,  name: trunk,                color: [135, 60, 0]}
  - {id: 72,  name: terrain,              color: [150, 240, 80]}
  - {id: 80,  name: pole,                 color: [255, 240, 150]}
  - {id: 81,  name: traffic-sign,         color: [255, 0, 0]}
  - {id: 99,  name: other-object,         color: [50, 255, 255]}
  - {id: 251, name: moving,               color: [230, 25, 25],   moving: true}
  - {id: 252, name: moving-car,           color: [100, 150, 245], moving: true}
  - {id: 253, name: moving-bicyclist,     color: [255, 40, 200],  moving: true}
  - {id: 254, name: moving-person,        color: [255, 30, 30],   moving: true}
  - {id: 255, name: moving-motorcyclist,  color: [150, 30, 90],   moving: true}
  - {id: 256, name: moving-on-rails,      color: [0, 0, 255],     moving: true}
  - {id: 257, name: moving-bus,           color: [100, 80, 250],  moving: true}
  - {id: 258, name: moving-truck,         color: [80, 30, 180],   moving: true}
  - {id: 259, name: moving-other-vehicle, color: [0, 0, 255],     moving: true}
