# confirmations
yes :- C : yes
yep :- C : yes
sure :- C : yes
no :- C : no
nope :- C : no
wrong :- C : no

# imperative
bring :- M/NP/NP : lambda y:p.(lambda x:i.(bring(x, y)))
bring :- M/PP/NP : lambda x:i.(lambda y:p.(bring(x, y)))
give :- M/NP/NP : lambda y:p.(lambda x:i.(bring(x, y)))
give :- M/PP/NP : lambda x:i.(lambda y:p.(bring(x, y)))
deliver :- M/NP/NP : lambda y:p.(lambda x:i.(bring(x, y)))
deliver :- M/PP/NP : lambda x:i.(lambda y:p.(bring(x, y)))
needs :- M/NP\NP : lambda y:p.(lambda x:i.(bring(x, y)))
walk :- M/PP : lambda x:l.(walk(x))
go :- M/PP : lambda x:l.(walk(x))
move :- M/PP : lambda x:l.(walk(x))
visit :- M/NP : lambda x:l.(walk(x))
