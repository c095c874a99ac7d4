# Object categories of the household world: size [x, y, z] (metres, upright bounding box),
# mass (kg) and the roles the world model needs. Every category used by the shared
# BEHAVIOR-100 activities is listed; a missing one is an error naming it (docs/world.md).
#
#   surface      things can rest on top of it (PLACE_ON_TOP target)
#   container    it has a cavity with an opening (PLACE_INSIDE target; openable ones must be open)
#   under_space  it stands on legs: PLACE_INSIDE puts an object on the floor beneath it
#   floor        a room floor (PLACE_ON_TOP puts an object on the floor)
#   agent        the robot (never an action object)
#   source       where a heat or cold source acts: inside (closed cavity) or ontop (hob, grill)
#
# Values are typical real-world dimensions and weights; the Simbody backend adds shapes.
categories:
  agent.n.01: {size: [0.6, 0.6, 1.6], mass: 60, agent: true}
  apple.n.01: {size: [0.08, 0.08, 0.08], mass: 0.2}
  ashcan.n.01: {size: [0.35, 0.35, 0.5], mass: 3, container: true}
  backpack.n.01: {size: [0.35, 0.2, 0.45], mass: 1, container: true}
  ball.n.01: {size: [0.22, 0.22, 0.22], mass: 0.45}
  banana.n.02: {size: [0.2, 0.04, 0.04], mass: 0.15}
  basket.n.01: {size: [0.4, 0.3, 0.25], mass: 0.8, container: true, surface: true}
  bathtub.n.01: {size: [1.7, 0.75, 0.6], mass: 60, container: true, surface: true}
  bed.n.01: {size: [2, 1.6, 0.6], mass: 60, surface: true, under_space: true}
  beverage.n.01: {size: [0.07, 0.07, 0.2], mass: 0.4}
  bin.n.01: {size: [0.4, 0.3, 0.3], mass: 1.5, container: true}
  blender.n.01: {size: [0.2, 0.2, 0.4], mass: 3, container: true}
  book.n.02: {size: [0.23, 0.16, 0.03], mass: 0.5, surface: true}
  bow.n.08: {size: [0.15, 0.15, 0.05], mass: 0.05}
  bowl.n.01: {size: [0.18, 0.18, 0.08], mass: 0.4, container: true}
  bracelet.n.02: {size: [0.08, 0.08, 0.02], mass: 0.05}
  bread.n.01: {size: [0.3, 0.12, 0.12], mass: 0.5}
  broom.n.01: {size: [0.3, 0.05, 1.3], mass: 0.8}
  brush.n.02: {size: [0.2, 0.06, 0.05], mass: 0.15}
  bucket.n.01: {size: [0.3, 0.3, 0.35], mass: 1.2, container: true}
  cabinet.n.01: {size: [0.8, 0.6, 0.9], mass: 40, container: true, surface: true}
  cake.n.03: {size: [0.25, 0.25, 0.12], mass: 1}
  caldron.n.01: {size: [0.4, 0.4, 0.4], mass: 4, container: true}
  candle.n.01: {size: [0.07, 0.07, 0.15], mass: 0.3}
  candy.n.01: {size: [0.03, 0.03, 0.02], mass: 0.01}
  car.n.01: {size: [4.5, 1.8, 1.5], mass: 1400, surface: true}
  carton.n.02: {size: [0.4, 0.3, 0.3], mass: 0.6, container: true, surface: true}
  carving_knife.n.01: {size: [0.35, 0.04, 0.02], mass: 0.2}
  casserole.n.02: {size: [0.3, 0.25, 0.1], mass: 1.5, container: true}
  catsup.n.01: {size: [0.07, 0.05, 0.2], mass: 0.4}
  chair.n.01: {size: [0.5, 0.5, 0.9], mass: 6, surface: true, under_space: true}
  chestnut.n.03: {size: [0.03, 0.03, 0.03], mass: 0.01}
  chicken.n.01: {size: [0.25, 0.2, 0.12], mass: 1.5}
  chip.n.04: {size: [0.2, 0.08, 0.28], mass: 0.2}
  cleansing_agent.n.01: {size: [0.08, 0.05, 0.22], mass: 0.5}
  cookie.n.01: {size: [0.06, 0.06, 0.01], mass: 0.02}
  countertop.n.01: {size: [2, 0.65, 0.9], mass: 80, surface: true}
  cup.n.01: {size: [0.08, 0.08, 0.1], mass: 0.25, container: true}
  date.n.08: {size: [0.04, 0.02, 0.02], mass: 0.01}
  detergent.n.02: {size: [0.15, 0.1, 0.3], mass: 2}
  dish.n.01: {size: [0.25, 0.25, 0.06], mass: 0.6, container: true, surface: true}
  dishtowel.n.01: {size: [0.4, 0.3, 0.01], mass: 0.1}
  dishwasher.n.01: {size: [0.6, 0.6, 0.85], mass: 45, container: true, surface: true}
  document.n.01: {size: [0.3, 0.21, 0.002], mass: 0.01, surface: true}
  door.n.01: {size: [0.9, 0.05, 2], mass: 25}
  dryer.n.01: {size: [0.6, 0.65, 0.85], mass: 40, container: true, surface: true}
  dustpan.n.02: {size: [0.3, 0.25, 0.08], mass: 0.3}
  earphone.n.01: {size: [0.15, 0.15, 0.05], mass: 0.1}
  egg.n.02: {size: [0.05, 0.04, 0.04], mass: 0.06}
  electric_refrigerator.n.01: {size: [0.8, 0.75, 1.8], mass: 90, container: true, surface: true, source: inside}
  envelope.n.01: {size: [0.23, 0.11, 0.005], mass: 0.02, surface: true}
  fish.n.02: {size: [0.35, 0.12, 0.06], mass: 0.8}
  floor.n.01: {size: [5, 5, 0], mass: 0, floor: true}
  folder.n.02: {size: [0.32, 0.24, 0.02], mass: 0.1, container: true, surface: true}
  food.n.01: {size: [0.15, 0.15, 0.08], mass: 0.3}
  food.n.02: {size: [0.15, 0.15, 0.08], mass: 0.3}
  fork.n.01: {size: [0.19, 0.03, 0.02], mass: 0.04}
  grill.n.02: {size: [1.2, 0.6, 1.1], mass: 40, surface: true, source: ontop}
  gym_shoe.n.01: {size: [0.3, 0.11, 0.12], mass: 0.35}
  hamburger.n.01: {size: [0.12, 0.12, 0.08], mass: 0.25}
  hand_towel.n.01: {size: [0.5, 0.3, 0.01], mass: 0.1}
  hanger.n.02: {size: [0.42, 0.01, 0.2], mass: 0.05}
  hardback.n.01: {size: [0.24, 0.17, 0.04], mass: 0.7, surface: true}
  highchair.n.01: {size: [0.6, 0.6, 1], mass: 8, surface: true, under_space: true}
  jar.n.01: {size: [0.1, 0.1, 0.15], mass: 0.4, container: true}
  jewelry.n.01: {size: [0.05, 0.05, 0.02], mass: 0.03}
  juice.n.01: {size: [0.08, 0.08, 0.25], mass: 1}
  knife.n.01: {size: [0.25, 0.03, 0.02], mass: 0.1}
  lemon.n.01: {size: [0.07, 0.06, 0.06], mass: 0.1}
  lettuce.n.03: {size: [0.18, 0.18, 0.15], mass: 0.5}
  makeup.n.01: {size: [0.08, 0.05, 0.03], mass: 0.05}
  marker.n.03: {size: [0.14, 0.02, 0.02], mass: 0.02}
  microwave.n.02: {size: [0.5, 0.4, 0.3], mass: 15, container: true, surface: true, source: inside}
  modem.n.01: {size: [0.2, 0.15, 0.04], mass: 0.4}
  mouse.n.04: {size: [0.11, 0.06, 0.04], mass: 0.1}
  mousetrap.n.01: {size: [0.1, 0.05, 0.02], mass: 0.03}
  mug.n.04: {size: [0.12, 0.09, 0.1], mass: 0.35, container: true}
  mushroom.n.05: {size: [0.05, 0.05, 0.05], mass: 0.02}
  necklace.n.01: {size: [0.1, 0.1, 0.01], mass: 0.03}
  newspaper.n.03: {size: [0.3, 0.28, 0.01], mass: 0.2, surface: true}
  notebook.n.01: {size: [0.3, 0.21, 0.02], mass: 0.3, surface: true}
  oatmeal.n.01: {size: [0.13, 0.13, 0.2], mass: 0.5}
  olive.n.04: {size: [0.02, 0.02, 0.03], mass: 0.005}
  oven.n.01: {size: [0.75, 0.65, 0.9], mass: 60, container: true, surface: true, source: inside}
  package.n.02: {size: [0.4, 0.3, 0.2], mass: 2, container: true, surface: true}
  pasta.n.02: {size: [0.2, 0.08, 0.05], mass: 0.5}
  peach.n.03: {size: [0.07, 0.07, 0.07], mass: 0.15}
  pen.n.01: {size: [0.14, 0.01, 0.01], mass: 0.01}
  perfume.n.02: {size: [0.06, 0.04, 0.1], mass: 0.2}
  piece_of_cloth.n.01: {size: [0.3, 0.3, 0.01], mass: 0.05}
  plate.n.04: {size: [0.26, 0.26, 0.02], mass: 0.5, surface: true}
  plywood.n.01: {size: [1.2, 0.6, 0.02], mass: 8, surface: true}
  pool.n.01: {size: [1.5, 1.5, 0.3], mass: 10, container: true}
  pop.n.02: {size: [0.07, 0.07, 0.12], mass: 0.35}
  pot_plant.n.01: {size: [0.25, 0.25, 0.4], mass: 3}
  pumpkin.n.02: {size: [0.3, 0.3, 0.25], mass: 4}
  radish.n.01: {size: [0.04, 0.04, 0.04], mass: 0.03}
  rag.n.01: {size: [0.3, 0.3, 0.01], mass: 0.05}
  receptacle.n.01: {size: [0.3, 0.3, 0.2], mass: 0.5, container: true}
  ribbon.n.01: {size: [0.3, 0.03, 0.01], mass: 0.01}
  sack.n.01: {size: [0.4, 0.25, 0.5], mass: 0.3, container: true}
  salad.n.01: {size: [0.2, 0.2, 0.1], mass: 0.4}
  sandwich.n.01: {size: [0.12, 0.12, 0.06], mass: 0.2}
  sauce.n.01: {size: [0.07, 0.07, 0.18], mass: 0.4}
  scanner.n.02: {size: [0.45, 0.3, 0.08], mass: 3, surface: true}
  scraper.n.01: {size: [0.2, 0.1, 0.02], mass: 0.1}
  screwdriver.n.01: {size: [0.2, 0.03, 0.03], mass: 0.1}
  scrub_brush.n.01: {size: [0.2, 0.07, 0.06], mass: 0.15}
  shampoo.n.01: {size: [0.07, 0.05, 0.2], mass: 0.4}
  sheet.n.03: {size: [2, 1.5, 0.01], mass: 0.6}
  shelf.n.01: {size: [1, 0.35, 1.8], mass: 30, surface: true}
  shirt.n.01: {size: [0.4, 0.3, 0.03], mass: 0.2}
  shower.n.01: {size: [0.9, 0.9, 2], mass: 50, container: true}
  sink.n.01: {size: [0.8, 0.6, 0.4], mass: 20, container: true, surface: true}
  soap.n.01: {size: [0.09, 0.06, 0.03], mass: 0.1}
  sock.n.01: {size: [0.25, 0.1, 0.02], mass: 0.04}
  sofa.n.01: {size: [2, 0.9, 0.85], mass: 50, surface: true, under_space: true}
  soup.n.01: {size: [0.16, 0.16, 0.08], mass: 0.4}
  spoon.n.01: {size: [0.17, 0.04, 0.02], mass: 0.03}
  stove.n.01: {size: [0.75, 0.65, 0.9], mass: 60, surface: true, source: ontop}
  strawberry.n.01: {size: [0.03, 0.03, 0.04], mass: 0.02}
  sugar.n.01: {size: [0.12, 0.08, 0.2], mass: 1}
  sunglass.n.01: {size: [0.15, 0.05, 0.05], mass: 0.03}
  sushi.n.01: {size: [0.05, 0.03, 0.03], mass: 0.03}
  sweater.n.01: {size: [0.5, 0.4, 0.05], mass: 0.5}
  table.n.02: {size: [1.5, 0.9, 0.75], mass: 30, surface: true, under_space: true}
  tea_bag.n.01: {size: [0.06, 0.05, 0.01], mass: 0.003}
  teapot.n.01: {size: [0.25, 0.16, 0.18], mass: 0.8, container: true}
  tile.n.01: {size: [0.3, 0.3, 0.01], mass: 1.5, surface: true}
  toilet.n.02: {size: [0.4, 0.7, 0.75], mass: 30, surface: true}
  tomato.n.01: {size: [0.07, 0.07, 0.06], mass: 0.15}
  toothbrush.n.01: {size: [0.19, 0.02, 0.02], mass: 0.02}
  towel.n.01: {size: [0.7, 0.4, 0.01], mass: 0.4}
  vegetable_oil.n.01: {size: [0.08, 0.08, 0.3], mass: 1}
  vidalia_onion.n.01: {size: [0.09, 0.09, 0.08], mass: 0.25}
  washer.n.03: {size: [0.6, 0.6, 0.85], mass: 70, container: true, surface: true}
  water.n.06: {size: [0.07, 0.07, 0.25], mass: 1}
  window.n.01: {size: [1, 0.1, 1.2], mass: 15}
  wreath.n.01: {size: [0.45, 0.45, 0.1], mass: 0.5}
