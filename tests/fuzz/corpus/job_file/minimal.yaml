name: minimal
robot: {model: elbow3}
task: {points: points.csv}
