# rules of the simulate stage (to be written)
