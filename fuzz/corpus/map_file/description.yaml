size: [4, 2]
resolution: 0.1
walls: [[0, 1, 4, 1]]
boxes: [[1, 0, 2, 0.5]]
openings: [[1.5, 0.8, 2, 1.2]]
