include 'nowhere.lua'
return {}
