controller: {law: "paper", gains: &g {kp: [1, 2], kv: &kv [3, 4]}}
name: 'quoted ''name'''
spacecraft: {mass: 1, inertia: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
payloads: [&p {mass: 1}, *p, {mass: 2, position: [0, 0, 0]}]
