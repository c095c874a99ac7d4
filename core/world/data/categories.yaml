# Object categories of the household world: size [x, y, z] (metres, upright bounding box),
# mass (kg) and the roles the world model needs. Every category used by the 100
# BEHAVIOR-100 activities is listed; a missing one is an error naming it (docs/world.md).
#
#   surface      things can rest on top of it (PLACE_ON_TOP target)
#   container    it has a cavity with an opening (PLACE_INSIDE target; openable ones must be open)
#   under_space  it stands on legs: PLACE_INSIDE puts an object on the floor beneath it
#   floor        a room floor (PLACE_ON_TOP puts an object on the floor)
#   agent        the robot (never an action object)
#   source       where a heat or cold source acts: inside (closed cavity) or ontop (hob, grill)
#   shape        the body the Simbody backend builds: box, cylinder, sphere, open_box, or a
#                furniture template (plugins/simulator/simbody/shapes.h)
#
# Values are typical real-world dimensions and weights.
categories:
  agent.n.01: {size: [0.6, 0.6, 1.6], mass: 60, agent: true}
  alarm.n.02: {size: [0.12, 0.07, 0.1], mass: 0.3, shape: box}
  apparel.n.01: {size: [0.45, 0.35, 0.04], mass: 0.3, shape: box}
  apple.n.01: {size: [0.08, 0.08, 0.08], mass: 0.2, shape: sphere}
  ashcan.n.01: {size: [0.35, 0.35, 0.5], mass: 3, container: true, shape: open_box}
  backpack.n.01: {size: [0.35, 0.2, 0.45], mass: 1, container: true, shape: open_box}
  ball.n.01: {size: [0.22, 0.22, 0.22], mass: 0.45, shape: sphere}
  banana.n.02: {size: [0.2, 0.04, 0.04], mass: 0.15, shape: box}
  basket.n.01: {size: [0.4, 0.3, 0.25], mass: 0.8, container: true, surface: true, shape: open_box}
  bathtub.n.01: {size: [1.7, 0.75, 0.6], mass: 60, container: true, surface: true, shape: tub}
  bed.n.01: {size: [2, 1.6, 0.6], mass: 60, surface: true, under_space: true, shape: bed}
  beef.n.02: {size: [0.2, 0.15, 0.05], mass: 0.5, shape: box}
  beer.n.01: {size: [0.07, 0.07, 0.24], mass: 0.6, shape: cylinder}
  beverage.n.01: {size: [0.07, 0.07, 0.2], mass: 0.4, shape: cylinder}
  bin.n.01: {size: [0.4, 0.3, 0.3], mass: 1.5, container: true, shape: open_box}
  blender.n.01: {size: [0.2, 0.2, 0.4], mass: 3, container: true, shape: open_box}
  book.n.02: {size: [0.23, 0.16, 0.03], mass: 0.5, surface: true, shape: box}
  bottle.n.01: {size: [0.08, 0.08, 0.28], mass: 0.8, shape: cylinder}
  bow.n.08: {size: [0.15, 0.15, 0.05], mass: 0.05, shape: box}
  bowl.n.01: {size: [0.18, 0.18, 0.08], mass: 0.4, container: true, shape: open_box}
  box.n.01: {size: [0.4, 0.3, 0.3], mass: 0.8, container: true, surface: true, shape: open_box}
  bracelet.n.02: {size: [0.08, 0.08, 0.02], mass: 0.05, shape: box}
  bread.n.01: {size: [0.3, 0.12, 0.12], mass: 0.5, shape: box}
  briefcase.n.01: {size: [0.45, 0.12, 0.33], mass: 2, container: true, shape: open_box}
  broccoli.n.02: {size: [0.15, 0.12, 0.15], mass: 0.3, shape: sphere}
  broom.n.01: {size: [0.3, 0.05, 1.3], mass: 0.8, shape: box}
  brush.n.02: {size: [0.2, 0.06, 0.05], mass: 0.15, shape: box}
  bucket.n.01: {size: [0.3, 0.3, 0.35], mass: 1.2, container: true, shape: open_box}
  cabinet.n.01: {size: [0.8, 0.6, 0.9], mass: 40, container: true, surface: true, shape: cabinet}
  cake.n.03: {size: [0.25, 0.25, 0.12], mass: 1, shape: cylinder}
  calculator.n.02: {size: [0.16, 0.08, 0.02], mass: 0.1, shape: box}
  caldron.n.01: {size: [0.4, 0.4, 0.4], mass: 4, container: true, shape: open_box}
  candle.n.01: {size: [0.07, 0.07, 0.15], mass: 0.3, shape: cylinder}
  candy.n.01: {size: [0.03, 0.03, 0.02], mass: 0.01, shape: box}
  car.n.01: {size: [4.5, 1.8, 1.5], mass: 1400, surface: true, shape: box}
  carrot.n.03: {size: [0.18, 0.03, 0.03], mass: 0.07, shape: box}
  carton.n.02: {size: [0.6, 0.45, 0.4], mass: 0.8, container: true, surface: true, shape: open_box}
  carving_knife.n.01: {size: [0.35, 0.04, 0.02], mass: 0.2, shape: box}
  casserole.n.02: {size: [0.3, 0.25, 0.1], mass: 1.5, container: true, shape: open_box}
  catsup.n.01: {size: [0.07, 0.05, 0.2], mass: 0.4, shape: box}
  cereal.n.03: {size: [0.2, 0.07, 0.3], mass: 0.5, shape: box}
  chair.n.01: {size: [0.5, 0.5, 0.9], mass: 6, surface: true, under_space: true, shape: chair}
  cheese.n.01: {size: [0.12, 0.08, 0.05], mass: 0.25, surface: true, shape: box}
  chestnut.n.03: {size: [0.03, 0.03, 0.03], mass: 0.01, shape: sphere}
  chicken.n.01: {size: [0.25, 0.2, 0.12], mass: 1.5, shape: box}
  chip.n.04: {size: [0.2, 0.08, 0.28], mass: 0.2, shape: box}
  christmas_tree.n.05: {size: [1.2, 1.2, 2], mass: 15, under_space: true, shape: table}
  cleansing_agent.n.01: {size: [0.08, 0.05, 0.22], mass: 0.5, shape: box}
  coffee_maker.n.01: {size: [0.25, 0.3, 0.35], mass: 4, shape: box}
  cookie.n.01: {size: [0.06, 0.06, 0.01], mass: 0.02, shape: cylinder}
  countertop.n.01: {size: [2, 0.65, 0.9], mass: 80, surface: true, shape: counter}
  cracker.n.01: {size: [0.05, 0.05, 0.005], mass: 0.005, shape: box}
  cube.n.05: {size: [0.05, 0.05, 0.05], mass: 0.02, shape: box}
  cup.n.01: {size: [0.08, 0.08, 0.1], mass: 0.25, container: true, shape: open_box}
  date.n.08: {size: [0.04, 0.02, 0.02], mass: 0.01, shape: box}
  detergent.n.02: {size: [0.15, 0.1, 0.3], mass: 2, shape: box}
  dish.n.01: {size: [0.25, 0.25, 0.06], mass: 0.6, container: true, surface: true, shape: open_box}
  dishtowel.n.01: {size: [0.4, 0.3, 0.01], mass: 0.1, shape: box}
  dishwasher.n.01: {size: [0.6, 0.6, 0.85], mass: 45, container: true, surface: true, shape: cabinet}
  document.n.01: {size: [0.3, 0.21, 0.002], mass: 0.01, surface: true, shape: box}
  door.n.01: {size: [0.9, 0.05, 2], mass: 25, shape: door}
  dryer.n.01: {size: [0.6, 0.65, 0.85], mass: 40, container: true, surface: true, shape: cabinet}
  duffel_bag.n.01: {size: [0.6, 0.3, 0.3], mass: 1.2, container: true, shape: open_box}
  dustpan.n.02: {size: [0.3, 0.25, 0.08], mass: 0.3, shape: box}
  earphone.n.01: {size: [0.15, 0.15, 0.05], mass: 0.1, shape: box}
  egg.n.02: {size: [0.05, 0.04, 0.04], mass: 0.06, shape: sphere}
  electric_refrigerator.n.01: {size: [0.8, 0.75, 1.8], mass: 90, container: true, surface: true, source: inside, shape: cabinet}
  envelope.n.01: {size: [0.23, 0.11, 0.005], mass: 0.02, surface: true, shape: box}
  facsimile.n.02: {size: [0.4, 0.35, 0.25], mass: 6, surface: true, shape: box}
  fish.n.02: {size: [0.35, 0.12, 0.06], mass: 0.8, shape: box}
  floor.n.01: {size: [5, 5, 0], mass: 0, floor: true, shape: floor}
  flour.n.01: {size: [0.15, 0.1, 0.25], mass: 1, shape: box}
  folder.n.02: {size: [0.32, 0.24, 0.02], mass: 0.1, container: true, surface: true, shape: open_box}
  food.n.01: {size: [0.15, 0.15, 0.08], mass: 0.3, shape: box}
  food.n.02: {size: [0.15, 0.15, 0.08], mass: 0.3, shape: box}
  fork.n.01: {size: [0.19, 0.03, 0.02], mass: 0.04, shape: box}
  grape.n.01: {size: [0.02, 0.02, 0.02], mass: 0.005, shape: sphere}
  grill.n.02: {size: [1.2, 0.6, 1.1], mass: 40, surface: true, source: ontop, shape: counter}
  gym_shoe.n.01: {size: [0.3, 0.11, 0.12], mass: 0.35, shape: box}
  hamburger.n.01: {size: [0.12, 0.12, 0.08], mass: 0.25, shape: cylinder}
  hammer.n.02: {size: [0.33, 0.12, 0.03], mass: 0.6, shape: box}
  hand_towel.n.01: {size: [0.5, 0.3, 0.01], mass: 0.1, shape: box}
  hanger.n.02: {size: [0.42, 0.01, 0.2], mass: 0.05, shape: box}
  hardback.n.01: {size: [0.24, 0.17, 0.04], mass: 0.7, surface: true, shape: box}
  hat.n.01: {size: [0.3, 0.3, 0.15], mass: 0.15, shape: cylinder}
  headset.n.01: {size: [0.2, 0.18, 0.08], mass: 0.25, shape: box}
  highchair.n.01: {size: [0.6, 0.6, 1], mass: 8, surface: true, under_space: true, shape: chair}
  highlighter.n.02: {size: [0.12, 0.02, 0.02], mass: 0.015, shape: box}
  jar.n.01: {size: [0.1, 0.1, 0.15], mass: 0.4, container: true, shape: open_box}
  jewelry.n.01: {size: [0.05, 0.05, 0.02], mass: 0.03, shape: box}
  juice.n.01: {size: [0.08, 0.08, 0.25], mass: 1, shape: cylinder}
  kettle.n.01: {size: [0.22, 0.16, 0.22], mass: 1, container: true, shape: open_box}
  knife.n.01: {size: [0.25, 0.03, 0.02], mass: 0.1, shape: box}
  lamp.n.02: {size: [0.3, 0.3, 1.5], mass: 4, shape: cylinder}
  lemon.n.01: {size: [0.07, 0.06, 0.06], mass: 0.1, shape: sphere}
  lettuce.n.03: {size: [0.18, 0.18, 0.15], mass: 0.5, shape: sphere}
  makeup.n.01: {size: [0.08, 0.05, 0.03], mass: 0.05, shape: box}
  marker.n.03: {size: [0.14, 0.02, 0.02], mass: 0.02, shape: box}
  meat.n.01: {size: [0.2, 0.15, 0.05], mass: 0.5, shape: box}
  melon.n.01: {size: [0.2, 0.2, 0.2], mass: 2, shape: sphere}
  microwave.n.02: {size: [0.5, 0.4, 0.3], mass: 15, container: true, surface: true, source: inside, shape: microwave}
  milk.n.01: {size: [0.1, 0.1, 0.25], mass: 1, shape: box}
  modem.n.01: {size: [0.2, 0.15, 0.04], mass: 0.4, shape: box}
  mouse.n.04: {size: [0.11, 0.06, 0.04], mass: 0.1, shape: box}
  mousetrap.n.01: {size: [0.1, 0.05, 0.02], mass: 0.03, shape: box}
  mug.n.04: {size: [0.12, 0.09, 0.1], mass: 0.35, container: true, shape: open_box}
  mushroom.n.05: {size: [0.05, 0.05, 0.05], mass: 0.02, shape: sphere}
  necklace.n.01: {size: [0.1, 0.1, 0.01], mass: 0.03, shape: box}
  newspaper.n.03: {size: [0.3, 0.28, 0.01], mass: 0.2, surface: true, shape: box}
  notebook.n.01: {size: [0.3, 0.21, 0.02], mass: 0.3, surface: true, shape: box}
  oatmeal.n.01: {size: [0.13, 0.13, 0.2], mass: 0.5, shape: cylinder}
  olive.n.04: {size: [0.02, 0.02, 0.03], mass: 0.005, shape: sphere}
  orange.n.01: {size: [0.08, 0.08, 0.08], mass: 0.2, shape: sphere}
  oven.n.01: {size: [0.75, 0.65, 0.9], mass: 60, container: true, surface: true, source: inside, shape: cabinet}
  package.n.02: {size: [0.4, 0.3, 0.2], mass: 2, container: true, surface: true, shape: open_box}
  pad.n.01: {size: [0.3, 0.22, 0.01], mass: 0.2, surface: true, shape: box}
  painting.n.01: {size: [0.6, 0.04, 0.45], mass: 2, shape: box}
  pan.n.01: {size: [0.28, 0.28, 0.06], mass: 1.2, container: true, surface: true, shape: open_box}
  parsley.n.02: {size: [0.15, 0.08, 0.05], mass: 0.05, shape: box}
  pasta.n.02: {size: [0.2, 0.08, 0.05], mass: 0.5, shape: box}
  peach.n.03: {size: [0.07, 0.07, 0.07], mass: 0.15, shape: sphere}
  pen.n.01: {size: [0.14, 0.01, 0.01], mass: 0.01, shape: box}
  pencil.n.01: {size: [0.18, 0.01, 0.01], mass: 0.01, shape: box}
  pencil_box.n.01: {size: [0.22, 0.08, 0.04], mass: 0.15, container: true, shape: open_box}
  perfume.n.02: {size: [0.06, 0.04, 0.1], mass: 0.2, shape: box}
  piece_of_cloth.n.01: {size: [0.3, 0.3, 0.01], mass: 0.05, shape: box}
  plate.n.04: {size: [0.26, 0.26, 0.02], mass: 0.5, surface: true, shape: cylinder}
  plaything.n.01: {size: [0.15, 0.1, 0.1], mass: 0.2, shape: box}
  plywood.n.01: {size: [1.2, 0.6, 0.02], mass: 8, surface: true, shape: box}
  pool.n.01: {size: [1.5, 1.5, 0.3], mass: 10, container: true, shape: open_box}
  pop.n.02: {size: [0.07, 0.07, 0.12], mass: 0.35, shape: cylinder}
  pork.n.01: {size: [0.2, 0.15, 0.05], mass: 0.5, shape: box}
  pot_plant.n.01: {size: [0.25, 0.25, 0.4], mass: 3, shape: cylinder}
  printer.n.03: {size: [0.45, 0.4, 0.25], mass: 8, surface: true, shape: box}
  pumpkin.n.02: {size: [0.3, 0.3, 0.25], mass: 4, shape: sphere}
  radish.n.01: {size: [0.04, 0.04, 0.04], mass: 0.03, shape: sphere}
  rag.n.01: {size: [0.3, 0.3, 0.01], mass: 0.05, shape: box}
  raspberry.n.02: {size: [0.02, 0.02, 0.02], mass: 0.004, shape: sphere}
  receptacle.n.01: {size: [0.3, 0.3, 0.2], mass: 0.5, container: true, shape: open_box}
  ribbon.n.01: {size: [0.3, 0.03, 0.01], mass: 0.01, shape: box}
  sack.n.01: {size: [0.4, 0.25, 0.5], mass: 0.3, container: true, shape: open_box}
  salad.n.01: {size: [0.2, 0.2, 0.1], mass: 0.4, shape: cylinder}
  sandal.n.01: {size: [0.28, 0.1, 0.05], mass: 0.25, shape: box}
  sandwich.n.01: {size: [0.12, 0.12, 0.06], mass: 0.2, shape: box}
  sauce.n.01: {size: [0.07, 0.07, 0.18], mass: 0.4, shape: cylinder}
  saucepan.n.01: {size: [0.2, 0.2, 0.12], mass: 1, container: true, shape: open_box}
  saw.n.02: {size: [0.6, 0.15, 0.02], mass: 0.6, shape: box}
  scanner.n.02: {size: [0.45, 0.3, 0.08], mass: 3, surface: true, shape: box}
  scraper.n.01: {size: [0.2, 0.1, 0.02], mass: 0.1, shape: box}
  screwdriver.n.01: {size: [0.2, 0.03, 0.03], mass: 0.1, shape: box}
  scrub_brush.n.01: {size: [0.2, 0.07, 0.06], mass: 0.15, shape: box}
  seat.n.03: {size: [0.45, 0.45, 0.45], mass: 4, surface: true, shape: box}
  shampoo.n.01: {size: [0.07, 0.05, 0.2], mass: 0.4, shape: box}
  sheet.n.03: {size: [2, 1.5, 0.01], mass: 0.6, shape: box}
  shelf.n.01: {size: [1, 0.35, 1.8], mass: 30, surface: true, shape: shelf}
  shirt.n.01: {size: [0.4, 0.3, 0.03], mass: 0.2, shape: box}
  shoe.n.01: {size: [0.3, 0.11, 0.12], mass: 0.4, shape: box}
  shower.n.01: {size: [0.9, 0.9, 2], mass: 50, container: true, shape: shower}
  sink.n.01: {size: [0.8, 0.6, 0.4], mass: 20, container: true, surface: true, shape: sink}
  snack_food.n.01: {size: [0.2, 0.08, 0.28], mass: 0.2, shape: box}
  soap.n.01: {size: [0.09, 0.06, 0.03], mass: 0.1, shape: box}
  sock.n.01: {size: [0.25, 0.1, 0.02], mass: 0.04, shape: box}
  sofa.n.01: {size: [2, 0.9, 0.85], mass: 50, surface: true, under_space: true, shape: sofa}
  soup.n.01: {size: [0.16, 0.16, 0.08], mass: 0.4, shape: cylinder}
  spoon.n.01: {size: [0.17, 0.04, 0.02], mass: 0.03, shape: box}
  stocking.n.01: {size: [0.2, 0.1, 0.45], mass: 0.1, container: true, shape: open_box}
  stove.n.01: {size: [0.75, 0.65, 0.9], mass: 60, surface: true, source: ontop, shape: counter}
  strawberry.n.01: {size: [0.03, 0.03, 0.04], mass: 0.02, shape: sphere}
  sugar.n.01: {size: [0.12, 0.08, 0.2], mass: 1, shape: box}
  sunglass.n.01: {size: [0.15, 0.05, 0.05], mass: 0.03, shape: box}
  sushi.n.01: {size: [0.05, 0.03, 0.03], mass: 0.03, shape: box}
  sweater.n.01: {size: [0.5, 0.4, 0.05], mass: 0.5, shape: box}
  table.n.02: {size: [1.5, 0.9, 0.75], mass: 30, surface: true, under_space: true, shape: table}
  tea_bag.n.01: {size: [0.06, 0.05, 0.01], mass: 0.003, shape: box}
  teapot.n.01: {size: [0.25, 0.16, 0.18], mass: 0.8, container: true, shape: open_box}
  tile.n.01: {size: [0.3, 0.3, 0.01], mass: 1.5, surface: true, shape: box}
  toilet.n.02: {size: [0.4, 0.7, 0.75], mass: 30, surface: true, shape: toilet}
  tomato.n.01: {size: [0.07, 0.07, 0.06], mass: 0.15, shape: sphere}
  toothbrush.n.01: {size: [0.19, 0.02, 0.02], mass: 0.02, shape: box}
  toothpaste.n.01: {size: [0.19, 0.04, 0.04], mass: 0.12, shape: box}
  towel.n.01: {size: [0.7, 0.4, 0.01], mass: 0.4, shape: box}
  tray.n.01: {size: [0.45, 0.35, 0.03], mass: 0.8, surface: true, shape: box}
  umbrella.n.01: {size: [0.9, 0.06, 0.06], mass: 0.4, shape: cylinder}
  underwear.n.01: {size: [0.25, 0.2, 0.01], mass: 0.05, shape: box}
  vacuum.n.04: {size: [0.35, 0.3, 1.1], mass: 6, shape: box}
  vegetable_oil.n.01: {size: [0.08, 0.08, 0.3], mass: 1, shape: cylinder}
  vehicle.n.01: {size: [2, 0.8, 1.1], mass: 150, surface: true, shape: box}
  vessel.n.03: {size: [0.15, 0.15, 0.25], mass: 0.6, container: true, shape: open_box}
  vidalia_onion.n.01: {size: [0.09, 0.09, 0.08], mass: 0.25, shape: sphere}
  washer.n.03: {size: [0.6, 0.6, 0.85], mass: 70, container: true, surface: true, shape: cabinet}
  water.n.06: {size: [0.07, 0.07, 0.25], mass: 1, shape: cylinder}
  window.n.01: {size: [1, 0.1, 1.2], mass: 15, shape: window}
  wrapping.n.01: {size: [0.5, 0.5, 0.002], mass: 0.02, shape: box}
  wreath.n.01: {size: [0.35, 0.35, 0.08], mass: 0.4, shape: cylinder}
  yogurt.n.01: {size: [0.08, 0.08, 0.1], mass: 0.15, shape: cylinder}
