#declare Grid = array[28888888][3]
