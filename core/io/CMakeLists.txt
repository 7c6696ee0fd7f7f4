# sources of core/io are added here
