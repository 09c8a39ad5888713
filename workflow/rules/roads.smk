# rules of the roads stage (to be written)
