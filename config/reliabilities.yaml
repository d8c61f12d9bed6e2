# Expert reliabilities: type -> source -> true word -> {said word: count}.
SemanticColor:
  Color:
    blue: {blue: 151}
    brown: {brown: 173}
    cyan: {cyan: 175}
    green: {green: 165}
    magenta: {magenta: 173}
    orange: {orange: 163}
    red: {red: 152}
    yellow: {yellow: 166}
  ColorPrototype:
    blue: {blue: 151}
    brown: {brown: 173}
    cyan: {cyan: 175}
    green: {green: 165}
    magenta: {magenta: 173}
    orange: {brown: 1, orange: 162}
    red: {red: 152}
    yellow: {yellow: 166}
SemanticSize:
  Geometry:
    medium: {big: 2, medium: 905, small: 2}
    small: {big: 2, medium: 51, small: 356}
Shape:
  FootprintShape:
    box: {box: 705, round: 195}
    round: {round: 418}
  Shape:
    box: {box: 900}
    round: {box: 99, round: 319}
