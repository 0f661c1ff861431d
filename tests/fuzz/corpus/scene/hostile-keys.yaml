arm: {type: planar, links: [{length: 1}]}
start: [0]
"\xff\x00": 1
? [a, b]
: c
