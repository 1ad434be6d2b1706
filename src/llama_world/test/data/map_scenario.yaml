name: from_map
map: tiny_map.yaml
start: {x: 0.2, y: -0.7}
goal: {x: 0.7, y: -0.7, tolerance: 0.2}
