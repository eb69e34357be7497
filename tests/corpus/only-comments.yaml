# a plan with nothing in it

# still nothing
