# sources of core/turns are added here
